#include "live_feed.hpp"

#include <spdlog/spdlog.h>

#include <memory>

#include "adapters/dds/endpoints.hpp"
#include "adapters/display/display_json.hpp"
#include "live_book.hpp"
#include "service/service_config.hpp"

namespace tma::display {

using namespace std::chrono;

namespace {

/// A writer whose offered QoS cannot meet this reader's request is never heard: said once
/// per such writer (issue 17: a mismatch is never silent).
std::function<void(std::uint32_t, const std::string&)> incompatible_warning(const std::string& topic) {
  return [topic](std::uint32_t total, const std::string& policy) {
    spdlog::warn("live: a {} writer offers less QoS than the display requests ({}; {} such writers so far): it is "
                 "not heard (docs/dds-interface.md)",
                 topic, policy, total);
  };
}

}  // namespace

void run_live(const DisplayOptions& o, EventHub& hub, service::StopSignal& stop) {
  service::ServiceConfig cfg = service::load_service_config(o.service_file);
  if (o.domain) cfg.dds.domain = *o.domain;
  if (!o.security_dir.empty()) cfg.dds.security = service::DdsSecuritySettings{true, o.security_dir};
  const double rate = o.rate.value_or(cfg.clock.rate);
  const double wall_interval_s = cfg.interval_s() / rate;

  SceneInfo info{cfg.name + " (live, DDS domain " + std::to_string(cfg.dds.domain) + ")", "live", cfg.interval_s(), rate};
  hub.set_scene(scene_json(cfg.airport, cfg.solver.model, info).dump());

  // Aircraft silent for the service's staleness limit (in wall time) leave the picture.
  const auto forget_after = duration_cast<LiveBook::Clock::duration>(duration<double>(cfg.picture.stale_after_s / rate));
  LiveBook book(cfg.solver.model.separation, forget_after, cfg.solver.model.horizon, cfg.interval_s());

  dds::DomainSettings ds;
  ds.domain_id = cfg.dds.domain;
  ds.qos_file = cfg.dds.qos_file;
  ds.participant_profile = dds::participant_profile_for_network(cfg.dds.network);
  ds.participant_name = "tma-display";
  if (cfg.dds.security.enabled) ds.security = dds::security_files(cfg.dds.security.dir, "display");
  dds::Domain domain(ds);

  dds::ReaderHandlers<dds::StateMessage> sh;
  sh.on_sample = [&book](dds::StateMessage&& s) { book.on_state(std::move(s), LiveBook::Clock::now()); };
  sh.on_disposed = [&book](const std::string& id) { book.on_state_disposed(id); };
  sh.on_matched = [](int writers) { spdlog::info("live: states from {} writer(s)", writers); };
  sh.on_incompatible_qos = incompatible_warning("states");
  dds::EndpointQos states_qos{"tma_states_reader", std::nullopt};
  states_qos.recycle_when_full = true;  // as the service: a source flooding new ids cannot fill it for good
  dds::Reader<dds::StateMessage> states(domain, cfg.dds.topics.states, states_qos, sh);

  dds::ReaderHandlers<dds::AdvisoryMessage> ah;
  ah.on_sample = [&book](dds::AdvisoryMessage&& a) { book.on_advisory(std::move(a)); };
  ah.on_disposed = [&book](const std::string& id) { book.on_advisory_disposed(id); };
  ah.on_matched = [](int writers) { spdlog::info("live: advisories from {} writer(s)", writers); };
  ah.on_incompatible_qos = incompatible_warning("advisories");
  ah.on_liveliness = [](int alive) {
    if (alive == 0) spdlog::warn("the advisory service is gone (liveliness lost)");
    else spdlog::info("advisory service alive ({} writer{})", alive, alive == 1 ? "" : "s");
  };
  dds::Reader<dds::AdvisoryMessage> advisories(domain, cfg.dds.topics.advisories,
                                               dds::EndpointQos{"tma_advisories_reader", std::nullopt}, ah);

  dds::ReaderHandlers<dds::StatusMessage> th;
  th.on_sample = [&book](dds::StatusMessage&& s) { book.on_status(std::move(s)); };
  th.on_matched = [](int writers) { spdlog::info("live: status from {} writer(s)", writers); };
  th.on_incompatible_qos = incompatible_warning("status");
  dds::Reader<dds::StatusMessage> status(domain, cfg.dds.topics.status, dds::EndpointQos{"tma_status_reader", std::nullopt},
                                         th);
  spdlog::info("live: domain {}, topics {}, {}, {}; interval {} s at rate {} ({:.3f} s wall)", cfg.dds.domain,
               cfg.dds.topics.states, cfg.dds.topics.advisories, cfg.dds.topics.status, cfg.interval_s(), rate,
               wall_interval_s);

  // Poll the book often enough that a frame follows its status within a few percent of a
  // 20x clock's half-second interval, and costs nothing when idle.
  const auto poll = milliseconds(20);
  const auto states_only_every = duration_cast<steady_clock::duration>(duration<double>(wall_interval_s));
  auto last_frame = steady_clock::now();
  while (!stop.wait_until(steady_clock::now() + poll)) {
    const auto now = steady_clock::now();
    const bool due = book.status_pending() || book.late_arrival() || (now - last_frame >= states_only_every);
    if (!due) continue;
    hub.publish("frame", frame_json(book.frame(now)).dump());
    last_frame = now;
  }
}

} // namespace tma::display
