#pragma once
/// @file sim_report_reader.hpp
/// @brief Reads back what sim_report.hpp writes (results.json and trajectory.csv), for the
/// tools that look at a finished run (tma-plot). Strict: a missing file, a missing column or
/// key, a cell that is not a number, or a track whose time goes back is an error that names
/// the file and the line (CSV) or the key (JSON).
#include <string>
#include <vector>

#include "core/plant_result.hpp"
#include "sim_report.hpp"

namespace tma::output {

/// results.json as read back: the run info and the per-aircraft results and totals
/// (`result.trajectory` stays empty; it is in trajectory.csv).
struct RunResults {
  RunInfo info;
  SimResult result;
};

/// Reads results.json; throws std::runtime_error naming the file and the key (or, for JSON
/// that does not parse, the line and column).
RunResults read_results_json(const std::string& path);

/// Reads trajectory.csv (the columns write_trajectory_csv writes, in any order; headings
/// back to model radians). Throws std::runtime_error naming the file and the line.
std::vector<TrajectoryRow> read_trajectory_csv(const std::string& path);

} // namespace tma::output
