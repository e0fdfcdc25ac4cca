#pragma once
/// @file reference_flight.hpp
/// @brief The yardstick a flown trajectory is judged against (issue 15, "a reference for
/// every flight"): the same aircraft, from the same entry state, flown by an ideal pilot in
/// calm air with the same performance model.
///
/// An arrival follows the intercept guidance (the shortest tangent-and-turn path to the
/// final approach, turns at most 25 deg of bank) at idle thrust, its height on the
/// reference profile (a continuous descent with the level deceleration to the gate speed
/// before the gate: costs/approach_profile.hpp, without the planning margin), until it
/// enters the landing envelope. A departure climbs at maximum thrust on the shortest turn
/// towards its exit point on the TMA boundary, accelerating to its target speed, levels at
/// its target height, and ends at the boundary. Time, fuel and turning come from the
/// dynamics of the rollout (step_air), one-second steps.
#include "aircraft_state.hpp"
#include "model_settings.hpp"
#include "performance_params.hpp"
#include "runway_frame.hpp"

namespace tma {

struct ReferenceFlight {
  bool reached = false;  ///< it landed (arrival) or left the TMA (departure) within an hour
  double time_s = 0;
  double fuel_kg = 0;
  double turn_deg = 0;   ///< total |heading change|
  double end_height_m = 0;  ///< where it landed or left the TMA
};

ReferenceFlight arrival_reference(const PerformanceParams& perf, const ModelSettings& model,
                                  const RunwayFrame& runway, const AircraftState& entry);

ReferenceFlight departure_reference(const PerformanceParams& perf, const ModelSettings& model,
                                    const AircraftState& start, real desired_bearing_rad, real target_alt_m,
                                    real target_tas_mps);

} // namespace tma
