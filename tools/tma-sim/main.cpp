/// tma-sim: runs a scenario in closed loop (MPC controller + plant, one process, no DDS)
/// and writes per-aircraft results (JSON), trajectories (CSV) and a summary table.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <iostream>

#include "adapters/performance/performance_catalog.hpp"
#include "solver_cli.hpp"
#include "sim_run.hpp"

int main(int argc, char** argv) {
  CLI::App app{"tma-sim: closed-loop SMC-MPC simulation of a TMA scenario"};
  tma::sim::SimOptions opt;
  app.add_option("scenario", opt.scenario_path, "scenario YAML (config/scenarios/*.yaml); required unless --list-types")
      ->check(CLI::ExistingFile);
  app.add_option("--solver", opt.solver_path, "solver profile YAML (default: the scenario's)")->check(CLI::ExistingFile);
  app.add_option("--openap", opt.openap_dir, "OpenAP data folder for types other than the built-in A320");
  app.add_option("--out", opt.out_dir, "folder for results.json and trajectory.csv")->capture_default_str();
  tma::tools::add_solver_overrides(app, opt.solver);
  app.add_option("--plant-seed", opt.plant_seed, "plant wind seed (overrides the scenario)");
  app.add_option("--first", opt.first_aircraft, "fly only the scenario's first N aircraft (a short version)")
      ->check(CLI::Range(1, 100000));
  app.add_flag("--quiet", opt.quiet, "no per-update lines");
  bool list_types = false;
  app.add_flag("--list-types", list_types,
               "print which model each type of --openap (or the built-in A320) gets, as a Markdown table, and exit");
  CLI11_PARSE(app, argc, argv);
  if (!list_types && opt.scenario_path.empty()) {
    return app.exit(CLI::RequiredError("scenario (or --list-types)"));
  }
  try {
    if (list_types) {
      const tma::performance::PerformanceCatalog types(opt.openap_dir);
      std::cout << tma::performance::type_models_markdown(types);
      return 0;
    }
    return tma::sim::run_sim(opt, std::cout);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
