/// tma-plant: simulated traffic over DDS. Publishes the states of a scenario's aircraft (the
/// scenario files of tma-sim) and flies them by the advisories it receives, with the plant
/// model of tma-sim and its own wind, so the whole loop runs across processes. Prints one
/// line per step and tma-sim's summary (landed, exited, fuel, minimum separation).
#include <CLI/CLI.hpp>
#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <csignal>
#include <filesystem>
#include <iostream>

#include "adapters/config/default_file.hpp"
#include "adapters/output/sim_report.hpp"
#include "core/trajectory_digest.hpp"
#include "plant_run.hpp"
#include "service/signal_watch.hpp"
#include "dds_cli.hpp"

int main(int argc, char** argv) {
  using namespace tma;
  // Before any thread: DDS threads inherit the blocked SIGINT/SIGTERM (signal_watch.hpp).
  service::StopSignal stop;
  service::SignalWatch signals([&stop](int sig) {
    spdlog::info("{} received: stopping", sig == SIGINT ? "SIGINT" : "SIGTERM");
    stop.request();
  });

  CLI::App app{"tma-plant: a scenario's traffic over DDS, flown by the advisories it receives"};
  std::string scenario_path, solver_path, openap_dir, out_dir;
  plant::PlantRunOptions o;
  std::optional<std::uint64_t> plant_seed;
  app.add_option("scenario", scenario_path, "scenario YAML (config/scenarios/*.yaml)")->required()->check(CLI::ExistingFile);
  app.add_option("--solver", solver_path, "solver profile for the model (default: the scenario's)")->check(CLI::ExistingFile);
  app.add_option("--openap", openap_dir, "OpenAP data folder for types other than the built-in A320");
  app.add_option("--plant-seed", plant_seed, "plant wind seed (overrides the scenario)");
  app.add_option("--domain", o.domain, "DDS domain id")->check(CLI::Range(0, 232))->capture_default_str();
  tools::add_dds_source_options(app, o.qos_file, o.network, o.security_dir);
  app.add_option("--rate", o.rate, "clock rate K (real time): K times faster than real time")
      ->check(CLI::Range(0.01, 1000.0))->capture_default_str();
  app.add_flag("--lockstep", o.lockstep, "wait for each update's advisories (reproduces tma-sim exactly)");
  app.add_option("--wait-service", o.wait_service_s, "seconds to wait for the service at start")->capture_default_str();
  app.add_option("--wait-readers", o.wait_readers,
                 "readers of the states to wait for at start: the service, and displays or recorders that must "
                 "see the first state")
      ->check(CLI::Range(1, 64))->capture_default_str();
  app.add_option("--step-timeout", o.step_timeout_s, "lockstep: seconds to wait for one update")->capture_default_str();
  app.add_option("--states-topic", o.topics.states)->capture_default_str();
  app.add_option("--frames-topic", o.topics.frames)->capture_default_str();
  app.add_option("--advisories-topic", o.topics.advisories)->capture_default_str();
  app.add_option("--status-topic", o.topics.status)->capture_default_str();
  app.add_option("--out", out_dir, "folder for results.json, trajectory.csv and advisories.csv (none when empty)");
  app.add_flag("--quiet", o.quiet, "no per-step lines");
  CLI11_PARSE(app, argc, argv);

  try {
    if (o.qos_file.empty()) o.qos_file = config::find_default_file("config/service/qos.xml", "--qos");
    const plant::PlantSetup setup = plant::load_plant_setup(scenario_path, solver_path, openap_dir, plant_seed);
    const plant::PlantRunResult run = plant::run_plant(setup, o, stop, std::cout);
    if (!run.service_found) return 3;
    output::RunInfo info;
    info.scenario = setup.scenario.name;
    info.airport = setup.airport.name;
    info.solver = setup.solver_name;
    info.backend = (run.service_backend.empty() ? std::string("?") : run.service_backend) + " over DDS";
    info.particles = setup.smc.particles;
    info.iterations = setup.smc.iterations;
    info.seed = setup.smc.seed;
    info.dt_s = setup.model.dt_s;
    if (!out_dir.empty()) {
      std::filesystem::create_directories(out_dir);
      output::write_results_json((std::filesystem::path(out_dir) / "results.json").string(), info, run.result);
      output::write_trajectory_csv((std::filesystem::path(out_dir) / "trajectory.csv").string(), run.result);
      plant::write_advisories_csv((std::filesystem::path(out_dir) / "advisories.csv").string(), run.advisories);
    }
    output::print_summary(std::cout, info, run.result);
    std::cout << "trajectory digest " << trajectory_digest_hex(run.result.trajectory) << std::endl;
    if (run.stopped) return 4;
    if (run.timeouts > 0) return 3;
    return (run.result.failed == 0 && run.result.separation_losses == 0) ? 0 : 1;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
