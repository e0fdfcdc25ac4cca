/// tma-replay: a recorded data set as a live feed. Reads, cleans and clips the flights of a
/// time window to the TMA, and publishes each flight's state as AircraftState samples on DDS,
/// at every update interval (interpolated) or at the recorded sampling, at real time or K
/// times faster. With tma-advisord on the same domain (same airport frame, interval and
/// rate) the service advises the recorded traffic: shadow mode.
///
/// Time convention: a sample's time_s is its recorded UTC time (s since 1970), at any rate;
/// the wall clock runs K times faster and the service, started with the same --rate, scales
/// its deadlines and staleness the same way. The service needs no epoch: it only compares
/// sample times with each other.
#include <spdlog/spdlog.h>

#include <csignal>
#include <cstdio>

#include "adapters/dds/messages.hpp"
#include "adapters/replay/replay_masses.hpp"
#include "adapters/replay/replay_plan.hpp"
#include "adapters/replay/replay_schedule.hpp"
#include "adapters/replay/replay_summary.hpp"
#include "adapters/traffic/recorded_traffic.hpp"
#include "adapters/traffic/utc_time.hpp"
#include "replay_options.hpp"
#include "replay_run.hpp"
#include "service/signal_watch.hpp"

namespace {

using namespace tma;

int run(tools::ReplayOptions& o, service::StopSignal& stop) {
  const tools::DatasetOptions& d = o.data;
  const traffic::RecordedTraffic traffic = traffic::load_recorded_traffic(d.dataset, d.runways_csv, d.airport, d.cleaning);
  replay::ReplayMasses masses(o.openap_dir);
  o.replay.id_chars = dds::IdlBounds::aircraft_id_chars;
  o.replay.callsign_chars = dds::IdlBounds::callsign_chars;
  const replay::ReplayPlan plan = replay::plan_replay(
      traffic.passages, o.replay, [&](const std::string& type, Role role) { return masses.mass_kg(type, role); });
  const std::vector<replay::ReplayFrame> frames = replay::schedule_replay(plan.flights);

  replay::ReplaySummary summary;
  summary.flights_read = traffic.flights_read;
  summary.records = traffic.records;
  summary.flights_cleaned = traffic.flights_cleaned;
  summary.passages = traffic.passages.size();
  summary.read_rejections = traffic.read_rejections;
  summary.cleaning_rejections = traffic.cleaning_rejections;
  summary.surrogate_types = masses.surrogate_types().size();
  replay::count_plan(plan, summary);
  if (frames.empty()) {
    std::fputs(replay::format_summary(summary).c_str(), stdout);
    spdlog::error("nothing to replay: no flight of {} is in the {:.0f} km TMA of {} in the window", d.dataset.path.string(),
                  d.airport.tma_radius_m / 1000.0, traffic.airport.name);
    return 2;
  }
  const double start_s = o.replay.window.from_s.value_or(frames.front().time_s);
  const double end_s = o.replay.window.to_s.value_or(frames.back().time_s);

  tools::FeedSettings fs;
  fs.domain = o.domain;
  fs.qos_file = o.qos_file;
  fs.network = o.network;
  fs.security_dir = o.security_dir;
  fs.states_topic = o.states_topic;
  fs.deadline_s = o.replay.interval_s / o.rate;
  tools::ReplayFeed feed(fs);
  spdlog::info("tma-replay: {} flights, {} samples, {} to {} at rate {} ({} sampling, interval {} s) on domain {} (network {}, DDS-Security {})",
               plan.flights.size(), plan.counts.samples, traffic::format_iso8601_utc(start_s),
               traffic::format_iso8601_utc(end_s), o.rate,
               o.replay.sampling == replay::ReplaySampling::Interval ? "interval" : "recorded", o.replay.interval_s,
               o.domain, o.network, o.security_dir.empty() ? std::string("off") : "on (" + o.security_dir + ", role source)");
  if (o.wait_subscriber_s > 0) {
    spdlog::info("waiting up to {} s for a subscriber on '{}'", o.wait_subscriber_s, o.states_topic);
    const auto limit = std::chrono::duration<double>(o.wait_subscriber_s);
    const auto until = std::chrono::steady_clock::now() + limit;
    while (!stop.requested() && feed.states().matched_readers() < 1 && std::chrono::steady_clock::now() < until) {
      feed.states().wait_for_readers(1, std::chrono::milliseconds(50));
    }
    if (stop.requested()) return 4;
    if (feed.states().matched_readers() < 1) {
      spdlog::error("no subscriber matched '{}' on domain {} within {} s (network {}: the service's dds.network and dds.security must be the same; a service that asks for a shorter Deadline "
                    "than interval / rate = {} s, i.e. runs faster or on a shorter interval, does not match)",
                    o.states_topic, o.domain, o.wait_subscriber_s, o.network, fs.deadline_s);
      return 3;
    }
  }
  tools::ProgressBar progress(!o.quiet, start_s, end_s);
  summary.published = tools::run_replay(plan, frames, tools::RunClock{start_s, o.rate}, feed, stop, progress);
  std::fputs(replay::format_summary(summary).c_str(), stdout);
  std::fflush(stdout);
  if (summary.published.stopped) return 4;
  return summary.published.failed == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  // Before any thread: DDS threads inherit the blocked SIGINT/SIGTERM (signal_watch.hpp).
  service::StopSignal stop;
  service::SignalWatch signals([&stop](int sig) {
    spdlog::info("{} received: stopping", sig == SIGINT ? "SIGINT" : "SIGTERM");
    stop.request();
  });
  int exit_code = 0;
  std::optional<tools::ReplayOptions> options = tools::parse_replay_options(argc, argv, exit_code);
  if (!options) return exit_code;
  try {
    return run(*options, stop);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
