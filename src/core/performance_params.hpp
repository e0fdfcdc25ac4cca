#pragma once
/// @file performance_params.hpp
/// @brief Plain performance data of one aircraft type (OpenAP model), usable on the device.
#include "constants.hpp"

namespace tma {

/// Speed-brake drag coefficient fully out, for every type (PerformanceParams::cd0_speed_brake).
constexpr real kSpeedBrakeCd0 = 0.02f;

/// Everything the dynamics need about a type, in SI. Filled from OpenAP's files by
/// `adapters/performance` or from the built-in A320 (`a320_performance()` in performance.hpp). Derived coefficients
/// (approach configuration, thrust references) are filled by `finalise_performance`.
struct PerformanceParams {
  // Masses (kg) and fuel capacity (litres).
  real mtow_kg = 0;
  real oew_kg = 0;
  real fuel_capacity_l = 0;
  // Aerodynamics (OpenAP drag polar).
  real wing_area_m2 = 0;
  real wing_span_m = 0;
  real cd0 = 0;             ///< clean zero-lift drag
  real k = 0;               ///< clean induced-drag factor
  real cd0_gear = 0;        ///< added by the landing gear
  /// Added by the speed brakes (flight spoilers) fully out. OpenAP has no figure for them;
  /// the default is ours: it about doubles an A320's idle descent rate at 250 kt, the rule
  /// of thumb for airliners' flight spoilers (2.1 to 4.1 deg at 1,500 m at constant speed,
  /// 900 ft/min more; test_dynamics SpeedBrakesSteepenTheIdleDescent).
  real cd0_speed_brake = kSpeedBrakeCd0;
  real flap_lambda_f = 0;   ///< OpenAP flap parameters
  real flap_cf_c = 0;
  real flap_sf_s = 0;
  bool rear_engines = false;
  // Engines (OpenAP engines.csv, Bartel & Young thrust model).
  int engine_count = 2;
  real engine_max_thrust_n = 0;   ///< static take-off thrust of one engine
  real bypass_ratio = 0;
  real engine_cruise_thrust_n = 0; ///< one engine at top of climb
  real cruise_mach = 0;
  real cruise_alt_m = 0;
  // Fuel flow (OpenAP fuel_models.csv).
  real fuel_c1 = 0, fuel_c2 = 0, fuel_c3 = 0;
  real fuel_scale = 1;  ///< ff_to(engine) / ff_to(reference engine of the fit)
  // Derived by finalise_performance().
  real cd0_approach = 0; ///< clean cd0 + flaps at the approach setting
  real k_approach = 0;   ///< induced-drag factor with flaps at the approach setting
  real vcas_ref_mps = 0; ///< CAS at cruise Mach and altitude (thrust model reference)
  real p_cruise_pa = 0;  ///< ISA pressure at cruise altitude
  real takeoff_mach_coef = 0;   ///< 0.377 (1 + bpr) / sqrt((1 + 0.82 bpr) G0), take-off thrust
  real takeoff_mach2_coef = 0;  ///< 0.23 + 0.19 sqrt(bpr), take-off thrust
  bool surrogate = false; ///< performance borrowed from another type (SPEC "Unknown types")
};

/// Flap deflection used in the approach configuration (SPEC defaults table).
constexpr real kApproachFlapDeg = 15.0f;

} // namespace tma
