#pragma once
/// @file fuel_estimate.hpp
/// @brief Settings and results shared by the three fuel estimates of a recorded flight
/// (fuel_estimate_1/2/3.hpp; report sections "Fuel Estimate 1", "Fuel Estimate 2",
/// "Comparison Between Fuel Estimates").
#include <vector>

#include "aircraft_state.hpp"

namespace tma {

struct FuelEstimateSettings {
  /// SPEC C6: the model's thrust lies between idle and maximum at the state. true: a
  /// required thrust outside is flown at the nearer limit (an engine below idle still burns
  /// idle flow; above maximum the track was flown with more than the model's climb thrust).
  /// false: the report's reading, the required thrust as it is; fuel_flow.hpp's soft clamp of
  /// the thrust ratio then sets the burn of a negative thrust.
  bool clip_thrust_to_limits = true;
  /// A pair of samples further apart than this is a gap in the recording, not a step: it
  /// burns nothing and is counted (the same limit as resample.hpp's).
  double max_gap_s = 300;
  /// A step starting slower than this (on the ground, or a dropped speed) is rejected: the
  /// climb angle and drag are meaningless there.
  real min_tas_mps = 30;
};

/// One model step of an estimate.
struct FuelEstimateStep {
  double time_s = 0;        ///< start of the step
  double dt_s = 0;
  Control control;          ///< the solved controls (throttle per SPEC C6, bank, climb)
  real required_thrust_n = 0;  ///< what reproduces the recorded change
  real thrust_n = 0;        ///< what the model flew (required, clipped per the settings)
  Wind wind;                ///< estimate 1's residual w_x, w_y; estimate 2 assumes none
  real fuel_kg = 0;         ///< >= 0 (report: no negative burn)
  real mass_kg = 0;         ///< after the step; never above the mass before it
  AircraftState predicted;  ///< the model's state at the end of the step
};

/// A whole flight's estimate.
struct FuelEstimate {
  double fuel_kg = 0;       ///< sum of the steps' burns (double: thousands of steps)
  real final_mass_kg = 0;
  std::vector<FuelEstimateStep> steps;
  int rejected_steps = 0;   ///< gaps, non-finite values, too slow: no burn, counted
  int above_max = 0;        ///< steps whose required thrust exceeds the model's maximum
  int below_idle = 0;       ///< steps whose required thrust is below idle
};

} // namespace tma
