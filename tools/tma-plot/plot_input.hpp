#pragma once
/// @file plot_input.hpp
/// @brief What the pictures draw, read from a finished run: the scenario, its airport and
/// solver profile (the project's config readers), results.json and trajectory.csv.
#include <string>
#include <vector>

#include "adapters/output/sim_report_reader.hpp"
#include "core/airport.hpp"
#include "core/model_settings.hpp"
#include "core/scenario.hpp"
#include "streamlines.hpp"

namespace tma::plot {

/// Where a run's files are: tma-sim's scenario and `--solver`, and the folder its `--out`
/// wrote (the same default).
struct PlotInputPaths {
  std::string scenario;    ///< the scenario YAML tma-sim ran
  std::string solver;      ///< solver profile YAML; empty: the scenario's (as tma-sim)
  std::string run_dir = "out";  ///< the folder tma-sim's --out wrote
  std::string trajectory;  ///< empty: <run_dir>/trajectory.csv
  std::string results;     ///< empty: <run_dir>/results.json
};

/// One aircraft's rows, in time order, with its role and outcome from results.json.
struct Track {
  std::string id;
  std::string type;
  Role role = Role::Arrival;
  Outcome outcome = Outcome::Flying;
  std::vector<TrajectoryRow> rows;
};

struct PlotInput {
  std::string scenario_name;
  bool independent = false;    ///< each aircraft flown alone, its time from its own start
  Airport airport;
  std::string solver_name;
  ModelSettings model;         ///< the profile's, with the airport's TMA radius
  std::vector<ScenarioAircraft> aircraft;  ///< as the scenario has them (exit bearings)
  output::RunResults results;
  std::vector<Track> tracks;   ///< in the order of their first row
  Streamlines flow;            ///< the arrival flow field's lines (the core's field, this model)
  std::vector<std::string> warnings;  ///< the files and the configs disagree (other names)
};

/// Reads everything; throws std::runtime_error naming the file (and line or key) of the
/// first problem.
PlotInput load_plot_input(const PlotInputPaths& paths);

/// Groups trajectory rows by aircraft and joins each group to its results.json entry;
/// throws naming `trajectory_file` when an id is not in the results.
std::vector<Track> make_tracks(const std::vector<TrajectoryRow>& rows, const std::vector<AircraftResult>& results,
                               const std::string& trajectory_file, const std::string& results_file);

} // namespace tma::plot
