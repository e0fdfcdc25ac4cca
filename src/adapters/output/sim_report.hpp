#pragma once
/// @file sim_report.hpp
/// @brief Writes a closed-loop run: per-aircraft results as JSON, trajectories as CSV, and
/// a summary table for the terminal.
#include <ostream>
#include <string>

#include "core/closed_loop.hpp"

namespace tma::output {

/// What the run was, for the JSON header.
struct RunInfo {
  std::string scenario;
  std::string airport;
  std::string solver;
  std::string backend;
  int particles = 0;
  int iterations = 0;
  std::uint64_t seed = 0;
  double dt_s = 0;
};

/// Results JSON: run info, totals and one object per aircraft.
void write_results_json(const std::string& path, const RunInfo& info, const SimResult& result);
/// Trajectory CSV: one row per aircraft per plant step (SI, plus compass heading). The
/// `throttle` column is the control as flown, signed: in [0, 1] engine throttle, below 0
/// idle thrust with the speed brakes out by its magnitude (aircraft_state.hpp Control).
void write_trajectory_csv(const std::string& path, const SimResult& result);
/// Summary table: one line per aircraft and the totals.
void print_summary(std::ostream& out, const RunInfo& info, const SimResult& result);

} // namespace tma::output
