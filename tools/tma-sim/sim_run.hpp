#pragma once
/// @file sim_run.hpp
/// @brief What tma-sim does, callable from tests: load configs, build the controller and
/// plant, run, write outputs.
#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <string>

#include "adapters/config/solver_config.hpp"
#include "core/closed_loop.hpp"

namespace tma::sim {

struct SimOptions {
  std::string scenario_path;
  std::string solver_path;   ///< empty: the scenario's default profile
  std::string openap_dir;    ///< empty: built-in A320 only
  std::string out_dir = "out";
  config::SolverOverrides solver;  ///< seed, particles, iterations, threads, backend
  std::optional<std::uint64_t> plant_seed;
  /// Fly only the scenario's first N aircraft (in file order): a short version of a long
  /// schedule, as the closed-loop tests fly the congested arrivals.
  std::optional<int> first_aircraft;
  bool quiet = false;
  bool write_files = true;
  /// Sees every update's log as it happens (a progress bar), beside the `progress` lines.
  std::function<void(const StepLog&)> on_step;
};

/// The solver profile a run uses: `options.solver_path`, else `scenario_default` (else the
/// built-in defaults), with the options' overrides (seed, particles, iterations, threads,
/// backend) applied.
config::SolverConfig solver_config(const SimOptions& options, const std::string& scenario_default);

/// Runs the scenario (each aircraft alone when the scenario says `independent`) and
/// returns the merged result; `backend_name` (optional) receives the backend used.
SimResult simulate(const SimOptions& options, std::ostream* progress, std::string* backend_name = nullptr);

/// simulate() plus the output files and the summary table; returns the process exit code
/// (0 when every aircraft landed or exited with no separation loss, 1 otherwise).
int run_sim(const SimOptions& options, std::ostream& out);

} // namespace tma::sim
