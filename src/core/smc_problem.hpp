#pragma once
/// @file smc_problem.hpp
/// @brief Host-side owner of one update's problem, and its set-up.
#include <vector>

#include "problem.hpp"
#include "wind_field.hpp"

namespace tma {

/// Owns the arrays a ProblemView points to.
struct SmcProblem {
  std::vector<AircraftTask> tasks;
  std::vector<PerformanceParams> perf;
  ModelSettings model;
  RunwayFrame arrival_runway;
  WindField wind;          ///< owns the arrays view().wind points to
  real start_time_s = 0;   ///< ProblemView::start_time_s

  int n_aircraft() const { return static_cast<int>(tasks.size()); }
  ProblemView view() const {
    ProblemView v;
    v.n_aircraft = n_aircraft();
    v.tasks = tasks.data();
    v.perf = perf.data();
    v.model = model;
    v.arrival_runway = arrival_runway;
    v.wind = wind.view();
    v.start_time_s = start_time_s;
    return v;
  }
};

/// Fills the per-update normalisers of each task: F_max = H dt FF(T_max) at the current
/// state (SPEC E3) and the altitude term's reach per step at gamma_max and v_max (SPEC E8).
void prepare_tasks(SmcProblem& problem);

} // namespace tma
