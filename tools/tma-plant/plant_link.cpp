#include "plant_link.hpp"

#include <spdlog/spdlog.h>

namespace tma::plant {

using namespace std::chrono;

PlantLink::PlantLink(const PlantRunOptions& o, std::optional<double> wall_interval_s, AdvisoryInbox& inbox) {
  dds::DomainSettings ds;
  ds.domain_id = o.domain;
  ds.qos_file = o.qos_file;
  ds.participant_profile = dds::participant_profile_for_network(o.network);
  ds.participant_name = "tma-plant";
  if (!o.security_dir.empty()) ds.security = dds::security_files(o.security_dir, "source");
  domain_ = std::make_unique<dds::Domain>(ds);
  // States every interval; advisories expected as often, with 1.5 intervals allowed.
  std::optional<double> offered, requested;
  if (wall_interval_s) {
    offered = *wall_interval_s;
    requested = 1.5 * *wall_interval_s;
  }
  states_ = std::make_unique<dds::Writer<dds::StateMessage>>(*domain_, o.topics.states,
                                                             dds::EndpointQos{"tma_states_writer", offered});
  frames_ = std::make_unique<dds::Writer<dds::FrameMessage>>(*domain_, o.topics.frames,
                                                             dds::EndpointQos{"tma_frames_writer", std::nullopt});
  dds::ReaderHandlers<dds::AdvisoryMessage> ah;
  ah.on_sample = [&inbox](dds::AdvisoryMessage&& a) { inbox.put(std::move(a)); };
  ah.on_disposed = [&inbox](const std::string& id) { inbox.remove(id); };
  ah.on_liveliness = [&inbox](int alive) {
    inbox.set_service_alive(alive);
    if (alive == 0) spdlog::warn("the advisory service is gone (liveliness lost): aircraft hold until it returns");
    else spdlog::info("advisory service alive ({} writer{})", alive, alive == 1 ? "" : "s");
  };
  ah.on_incompatible_qos = [](std::uint32_t total, const std::string& policy) {
    spdlog::warn("advisories reader: an advisory writer offers less QoS than this reader requests ({}; {} such "
                 "writers so far): its advisories are not heard (docs/dds-interface.md)",
                 policy, total);
  };
  advisories_ = std::make_unique<dds::Reader<dds::AdvisoryMessage>>(
      *domain_, o.topics.advisories, dds::EndpointQos{"tma_advisories_reader", requested}, ah);
  dds::ReaderHandlers<dds::StatusMessage> sh;
  sh.on_sample = [&inbox](dds::StatusMessage&& s) { inbox.put_status(std::move(s)); };
  status_ = std::make_unique<dds::Reader<dds::StatusMessage>>(*domain_, o.topics.status,
                                                              dds::EndpointQos{"tma_status_reader", std::nullopt}, sh);
}

PlantLink::~PlantLink() {
  status_.reset();
  advisories_.reset();
  frames_.reset();
  states_.reset();
  domain_.reset();
}

bool PlantLink::wait_for_service(milliseconds timeout, bool lockstep, int state_readers) {
  const auto until = steady_clock::now() + timeout;
  auto left = [&] { return std::max(milliseconds(0), duration_cast<milliseconds>(until - steady_clock::now())); };
  return states_->wait_for_readers(state_readers, left()) && (!lockstep || frames_->wait_for_readers(1, left())) &&
         advisories_->wait_for_writers(1, left()) && status_->wait_for_writers(1, left());
}

} // namespace tma::plant
