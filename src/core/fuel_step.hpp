#pragma once
/// @file fuel_step.hpp
/// @brief One step of a fuel estimate flown forward by the model: the solved climb, bank and
/// required thrust become a throttle (SPEC C6) and step_dynamics (report eq. hor) gives the
/// burn and the next state, under the report's rule that no step burns negative fuel.
#include "aircraft_state.hpp"
#include "drag.hpp"
#include "fuel_estimate.hpp"
#include "performance_params.hpp"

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

} // namespace tma
