#include "display_options.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <stdexcept>

#include "adapters/config/default_file.hpp"

namespace tma::display {

std::optional<int> parse_display_options(int argc, char** argv, DisplayOptions& o) {
  CLI::App app{"tma-display: the controller display, a web page of the traffic, the advisories and the service's health"};
  std::string listen = "127.0.0.1:8090";
  app.add_option("--listen", listen, "ADDR:PORT to serve the page on (loopback unless told otherwise; port 0: any)")
      ->capture_default_str();
  app.add_option("--play", o.play_dir, "play back a finished tma-sim run: the folder of its results.json and trajectory.csv")
      ->check(CLI::ExistingDirectory);
  app.add_option("--scenario", o.scenario, "playback: the run's scenario YAML (default: <run>/scenario.yaml)")
      ->check(CLI::ExistingFile);
  app.add_option("--solver", o.solver, "playback: the run's solver profile (default: the scenario's)")->check(CLI::ExistingFile);
  app.add_option("--rate", o.rate, "playback: K times real time (default 1); live: the service's clock rate K (default: its file's)")
      ->check(CLI::Range(0.01, 1000.0));
  app.add_flag("--loop", o.loop, "playback: start again after the last step");
  app.add_flag("--wait-for-browser", o.wait_for_browser,
               "playback: start when the first browser connects (it sees the run from its first step)");
  app.add_option("--service", o.service_file,
                 "live: the service's YAML (airport, solver, DDS domain, topics, QoS; default: "
                 "config/service/advisord.yaml in the working folder or a folder above the executable)")
      ->check(CLI::ExistingFile);
  app.add_option("--domain", o.domain, "live: DDS domain id (default: the service file's)")->check(CLI::Range(0, 232));
  app.add_option("--security", o.security_dir,
                 "live: DDS-Security on, with the display role of this folder (made by scripts/dds-security.sh; "
                 "default: the service file's dds.security)")
      ->check(CLI::ExistingDirectory);
  try {
    app.parse(argc, argv);
    parse_listen(listen, o.server);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::invalid_argument& e) {
    std::cerr << "tma-display: " << e.what() << "\n";
    return 2;
  }
  if (!o.playback() && o.service_file.empty()) {
    try {
      o.service_file = config::find_default_file("config/service/advisord.yaml", "--service");
    } catch (const std::runtime_error& e) {
      std::cerr << "tma-display: " << e.what() << "\n";
      return 2;
    }
  }
  if (o.playback() && o.scenario.empty()) {
    const auto beside = std::filesystem::path(o.play_dir) / "scenario.yaml";  // tma-refly writes one
    if (!std::filesystem::exists(beside)) {
      std::cerr << "tma-display: --play " << o.play_dir
                << ": name the run's scenario with --scenario (the run's folder has no scenario.yaml)\n";
      return 2;
    }
    o.scenario = beside.string();
  }
  return std::nullopt;
}

} // namespace tma::display
