#pragma once
/// @file model_settings.hpp
/// @brief Settings of the prediction model, constraints and costs (SPEC defaults table).
/// Plain data, passed by value to host and device code. Every field is a config setting.
#include "constants.hpp"

namespace tma {

/// Unary flight-envelope limits (report section "Constraint Handling").
struct EnvelopeLimits {
  real z_min_m = 150.0f;        ///< SPEC: the landing envelope lies above 150 m
  real z_max_m = 12000.0f;
  real climb_min_rad = -6.0f * kDegToRad;
  real climb_max_rad = 10.0f * kDegToRad;
  real bank_max_rad = 25.0f * kDegToRad;  ///< |phi| <= bank_max
  real tas_min_mps = 70.0f;
  real tas_max_mps = 180.0f;
  bool low_altitude_speed_limit = true;   ///< 250 kt below 10,000 ft
  real low_altitude_tas_max_mps = 128.6f;
  real low_altitude_ceiling_m = 3048.0f;
};

/// Cylinder separation minima, centre to centre (SPEC C7, report eq. avoidance).
struct SeparationMinima {
  real horizontal_m = 5556.0f;  ///< 3 NM = 2 P_r
  real vertical_m = 304.8f;     ///< 1,000 ft = 2 P_h
  /// Added to the horizontal minimum in the optimiser's predictions only (the plant and
  /// every report use the minimum itself). The predictions sample only SampleSchedule(J)
  /// winds, so plans sit right at the minimum and the true wind's tail can close it; a
  /// buffer, as controllers keep one, covers that. 0 is the report's formulation.
  real planning_buffer_m = 0.0f;
};

/// Landing envelope in the arrival runway's frame (SPEC E6, report eqs TO_init).
struct LandingEnvelope {
  real radius_m = 10000.0f;            ///< P_runway
  real cone_rad = 10.0f * kDegToRad;   ///< P_chi, used for the cone and the heading
  real glide_rad = 3.0f * kDegToRad;   ///< beta_f
  real glide_tol_rad = 1.0f * kDegToRad; ///< P_beta
  real tas_max_mps = 90.0f;            ///< P_vs
};

/// When an arrival flies in the approach configuration (SPEC defaults table).
struct ApproachConfigSettings {
  real distance_m = 20000.0f;    ///< within this distance of the threshold
  real tas_below_mps = 100.0f;   ///< and slower than this
  real gear_below_m = 600.0f;    ///< gear down below this height
};

/// Departure cost weights alpha_1..4 (report table "coeff"): bearing, fuel, altitude, speed.
struct DepartureWeights {
  real bearing = 0.4f;
  real fuel = 0.1f;
  real altitude = 0.25f;
  real speed = 0.25f;
};

/// Arrival cost weights (SPEC E7): flow-field heading, descent angle, fuel, and the
/// approach-speed extension (costs/approach_speed.hpp; 0 keeps the report's cost).
struct ArrivalWeights {
  real heading = 0.25f;
  real descent = 0.65f;
  real fuel = 0.10f;
  real speed = 0.0f;
};

/// Nominal approach-speed profile of the approach-speed term.
struct ApproachSpeedProfile {
  real entry_tas_mps = 128.6f;  ///< far from the runway: 250 kt
  real gate_tas_mps = 85.0f;    ///< at the landing envelope's radius, under P_vs
  real ramp_m = 20000.0f;       ///< arc distance over which the speed falls
};

/// Scales of the terms that have no natural bound (SPEC E8).
struct CostScales {
  real speed_mps = 50.0f;
  real descent_rad = 10.0f * kDegToRad;
};

/// Arrival flow field (flow_field.hpp): SPEC E4 circles, bounded in radius.
struct FlowFieldSettings {
  real max_radius_m = 15000.0f;  ///< R_max; 0 = unbounded (pure SPEC E4)
};

/// Everything the rollout needs besides the aircraft themselves.
struct ModelSettings {
  real dt_s = 10.0f;  ///< MPC step
  int horizon = 6;    ///< H
  real tma_radius_m = 30000.0f;  ///< D_TMA: departures leave the problem beyond it
  EnvelopeLimits envelope;
  SeparationMinima separation;
  LandingEnvelope landing;
  FlowFieldSettings flow;
  ApproachConfigSettings approach;
  DepartureWeights departure_weights;
  ArrivalWeights arrival_weights;
  ApproachSpeedProfile approach_speed;
  CostScales scales;
};

/// Largest horizon a rollout supports (stack arrays); checked at start-up.
constexpr int kMaxHorizon = 32;
/// Largest number of aircraft in one problem; checked at start-up.
constexpr int kMaxAircraft = 64;

} // namespace tma
