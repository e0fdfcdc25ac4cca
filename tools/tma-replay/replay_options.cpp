#include "replay_options.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <stdexcept>

#include "adapters/config/default_file.hpp"
#include "dds_cli.hpp"

namespace tma::tools {

std::optional<ReplayOptions> parse_replay_options(int argc, char** argv, int& exit_code) {
  ReplayOptions o;
  CLI::App app{"tma-replay: a recorded data set's flights in the TMA as live AircraftState samples over DDS, "
               "at real time or K times faster (exit 0 done, 2 bad option or data, 3 no subscriber, 4 stopped)"};
  DatasetCli data(app, o.data, 50.0);
  std::string sampling = "interval";
  app.add_option("--sampling", sampling,
                 "interval: every flight at every update interval (interpolated); recorded: the recorded points")
      ->check(CLI::IsMember({"interval", "recorded"}))
      ->capture_default_str();
  app.add_option("--interval", o.replay.interval_s, "update interval of the service (its mpc.dt_s), s")
      ->check(CLI::Range(0.1, 600.0))->capture_default_str();
  app.add_option("--max-gap", o.replay.max_gap_s, "interval sampling: no samples across a recorded gap longer than this, s")
      ->check(CLI::Range(1.0, 86400.0))->capture_default_str();
  app.add_option("--rate", o.rate, "clock rate K: K times faster than real time (the service's --rate)")
      ->check(CLI::Range(0.01, 10000.0))->capture_default_str();
  app.add_option("--domain", o.domain, "DDS domain id")->check(CLI::Range(0, 232))->capture_default_str();
  tools::add_dds_source_options(app, o.qos_file, o.network, o.security_dir);
  app.add_option("--states-topic", o.states_topic)->capture_default_str();
  app.add_option("--openap", o.openap_dir, "OpenAP data folder for the mass estimates of types other than the A320")
      ->check(CLI::ExistingDirectory);
  app.add_option("--wait-subscriber", o.wait_subscriber_s,
                 "seconds to wait for a state subscriber (the service) before starting; 0: start at once")
      ->check(CLI::Range(0.0, 3600.0))->capture_default_str();
  app.add_flag("--quiet", o.quiet, "no progress bar (none either when stderr is not a terminal)");
  if (!data.parse(app, argc, argv, "tma-replay", exit_code)) return std::nullopt;
  if (o.qos_file.empty()) {
    try {
      o.qos_file = config::find_default_file("config/service/qos.xml", "--qos");
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "tma-replay: %s\n", e.what());
      exit_code = 2;
      return std::nullopt;
    }
  }
  o.replay.window = o.data.window;
  o.replay.sampling = sampling == "recorded" ? replay::ReplaySampling::Recorded : replay::ReplaySampling::Interval;
  return o;
}

} // namespace tma::tools
