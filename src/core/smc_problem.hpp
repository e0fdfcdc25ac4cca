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
  /// Per task (empty: none): the distance to go the landing sequence asks of an arrival
  /// (landing_sequence.hpp), to which prepare_tasks stretches its path; 0 for none.
  std::vector<real> sequence_distance_m;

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
/// state (SPEC E3) and the altitude term's reach per step at gamma_max and v_max (SPEC E8);
/// with the reference profile on, each arrival's profile and distance to go.
void prepare_tasks(SmcProblem& problem);

/// Distance an aircraft flies level at height z_m with idle thrust while it slows from
/// from_tas to to_tas, in the configuration the plant gives it near the runway (flaps
/// below ApproachConfigSettings::tas_below_mps): the reference profile's level segment.
real idle_level_decel_distance_m(const PerformanceParams& perf, const ModelSettings& m, real z_m, real from_tas_mps,
                                 real to_tas_mps, real mass_kg);

/// The reference approach profile (costs/approach_profile.hpp) of an arrival of this type
/// and `now`'s mass, from the nominal entry speed (ApproachSpeedProfile::entry_tas_mps).
ApproachProfile approach_profile_for(const PerformanceParams& perf, const ModelSettings& m, const AircraftState& now);

} // namespace tma
