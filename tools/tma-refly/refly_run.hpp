#pragma once
/// @file refly_run.hpp
/// @brief What tma-refly does, callable from tests: read the data set in the airport file's
/// frame, build the window's scenario (adapters/refly), write it as YAML, fly it with
/// tma-sim's run (tools/tma-sim/sim_run.hpp), estimate F_1 and F_2 on each flight's recorded
/// segment with the same performance model, and tabulate.
#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <string>

#include "adapters/config/solver_config.hpp"
#include "adapters/refly/refly_scenario.hpp"
#include "adapters/traffic/cleaning_settings.hpp"
#include "adapters/traffic/dataset.hpp"
#include "adapters/traffic/recorded_traffic.hpp"
#include "core/airport.hpp"
#include "core/plant_result.hpp"
#include "refly_table.hpp"

namespace tma::refly {

struct ReflyOptions {
  traffic::DatasetSpec dataset;          ///< format and path (airport_icao: the airport file's name)
  std::string airport_path;              ///< config/airports/*.yaml
  std::optional<double> radius_km;       ///< overrides the airport file's TMA radius
  double from_s = 0, to_s = 0;           ///< the UTC window
  std::string solver_path;               ///< solver profile
  std::string openap_dir;                ///< "" = the built-in A320 for every type
  std::string out_dir = "out/refly";
  config::SolverOverrides solver;        ///< seed, particles, iterations, threads, backend
  std::optional<std::uint64_t> plant_seed;
  double grace_s = 1800;                 ///< flown after the window's end
  std::string arrival_runway, departure_runway;  ///< "" = from the data
  bool spec_departure_targets = false;  ///< SPEC's 10,000 m / 128.6 m/s instead of the recorded exit
  bool whole_passage = false;            ///< arrivals' recorded segment to the track's end, not the gate
  std::string wind_yaml = "{kind: correlated}";
  traffic::CleaningSettings cleaning;
  /// Sees every closed-loop update as it happens (tma-study's progress bar).
  std::function<void(const StepLog&)> on_step;
};

/// The airport file (with the options' radius) and the data set read, cleaned and clipped
/// in its frame: what every window of a day shares, so a study reads the data once.
struct ReflyInput {
  Airport airport;
  traffic::RecordedTraffic traffic;
};

/// Throws what the airport loader and the readers throw.
ReflyInput load_refly_input(const ReflyOptions& options);

struct ReflyRun {
  ReflyScenario scenario;
  SimResult sim;
  ReflyTable table;
  std::string backend;
  std::string scenario_yaml;  ///< where the scenario was written
};

/// Builds, writes and flies the window; `progress` (optional) gets a line per update.
/// Throws std::runtime_error (a bad file, a window with no flight, an unknown runway).
ReflyRun run_refly(const ReflyOptions& options, std::ostream* progress);

/// The same on data already read (the options' dataset and airport are not read again).
ReflyRun run_refly(const ReflyOptions& options, const ReflyInput& input, std::ostream* progress);

/// Writes a run's results.json, trajectory.csv, table.csv and table.md into options.out_dir.
void write_refly_files(const ReflyOptions& options, const ReflyRun& run);

/// run_refly plus the output files (table.csv, table.md, results.json, trajectory.csv) and
/// the summary on `out`. Returns 0 when every flight finished by the window's end with no
/// separation loss, 1 otherwise. `run` (optional) receives what run_refly returned.
int run_refly_tool(const ReflyOptions& options, std::ostream& out, std::ostream* progress, ReflyRun* run = nullptr);

} // namespace tma::refly
