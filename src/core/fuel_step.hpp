#pragma once
/// @file fuel_step.hpp
/// @brief One step of a fuel estimate flown forward by the model: the solved climb, bank and
/// required thrust become a throttle (SPEC C6) and step_dynamics (report eq. hor) gives the
/// burn and the next state, under the report's rule that no step burns negative fuel.
#include <vector>

#include "aircraft_state.hpp"
#include "drag.hpp"
#include "fuel_estimate.hpp"
#include "performance_params.hpp"
#include "recorded_sample.hpp"

namespace tma {

/// What the estimates solved for one step.
struct SolvedStep {
  real climb_rad = 0;
  real bank_rad = 0;
  real required_thrust_n = 0;
  Wind wind;
};

/// Flies `solved` from state s (its mass is the estimate's running mass) for dt_s and
/// records it in `out`: counts the thrust outside the limits, clips it when the settings
/// say so, and keeps fuel >= 0 and the mass from rising ("Comparison Between Fuel
/// Estimates": "restricted from burning negative fuel and gaining weight").
FuelEstimateStep fly_solved_step(const PerformanceParams& p, AeroConfig cfg, const AircraftState& s,
                                 const SolvedStep& solved, double time_s, double dt_s,
                                 const FuelEstimateSettings& settings, FuelEstimate& out);

/// Whether a pair of samples can be a step: finite values, 0 < dt <= max gap, and the
/// speed that sets the climb angle and drag at least the settings' minimum.
bool usable_step(const AircraftState& a, const AircraftState& b, double dt_s, real start_tas_mps,
                 const FuelEstimateSettings& settings);

/// The walk the step-by-step estimates (1 and 2) share: over each usable pair of samples,
/// `solve(a, b, dt, s)` solves the step from s (a's state at the running mass; it may set
/// the speed the estimate flies at) and fly_solved_step flies it; unusable pairs are counted.
template <class Solve>
FuelEstimate estimate_step_by_step(const PerformanceParams& p, const std::vector<RecordedSample>& track,
                                   real start_mass_kg, const FuelEstimateSettings& settings, Solve solve) {
  FuelEstimate out;
  out.final_mass_kg = start_mass_kg;
  real mass = start_mass_kg;
  for (std::size_t k = 0; k + 1 < track.size(); ++k) {
    const RecordedSample& a = track[k];
    const RecordedSample& b = track[k + 1];
    const double dt_s = b.time_s - a.time_s;
    // The recorded airspeed says whether the aircraft flies (estimate 2's v^ may be far
    // below it: a circle inside one interval, its known weakness, kept as it is).
    if (!usable_step(a.state, b.state, dt_s, a.state.tas_mps, settings)) {
      ++out.rejected_steps;
      continue;
    }
    AircraftState s = a.state;
    s.mass_kg = mass;
    const SolvedStep solved = solve(a, b, static_cast<real>(dt_s), s);
    out.steps.push_back(fly_solved_step(p, a.config, s, solved, a.time_s, dt_s, settings, out));
    mass = out.steps.back().mass_kg;
  }
  return out;
}

} // namespace tma
