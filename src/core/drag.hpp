#pragma once
/// @file drag.hpp
/// @brief Lift and drag: OpenAP drag polar, clean and approach configurations.
#include <cmath>

#include "atmosphere.hpp"
#include "control_trig.hpp"
#include "hd.hpp"
#include "performance_params.hpp"

namespace tma {

/// Aerodynamic configuration: clean, or flaps at the approach setting with or without gear.
enum class AeroConfig : int { Clean = 0, Approach = 1, ApproachGearDown = 2 };

/// Drag (N) for level-equivalent lift m g cos(gamma) (data README "Clean drag"); in a
/// coordinated turn the lift is m g cos(gamma) / cos(phi) (SPEC C3).
TMA_HD inline real drag_n(const PerformanceParams& p, AeroConfig cfg, real mass_kg, real tas_mps,
                          const Air& air, const ControlTrig& trig) {
  const real rho = air.density;
  real qs = 0.5f * rho * tas_mps * tas_mps * p.wing_area_m2;
  qs = qs > 1e-3f ? qs : 1e-3f;
  const real lift = mass_kg * kG0 * trig.cos_climb / trig.cos_bank;
  const real cl = lift / qs;
  real cd0 = p.cd0;
  real k = p.k;
  if (cfg != AeroConfig::Clean) {
    cd0 = p.cd0_approach;
    k = p.k_approach;
    if (cfg == AeroConfig::ApproachGearDown) cd0 += p.cd0_gear;
  }
  return (cd0 + k * cl * cl) * qs;
}

/// Drag (N) the speed brakes add, deployed a fraction `deployed` (0 to 1) of their travel:
/// the increment of zero-lift drag grows linearly with the deflection.
TMA_HD inline real speed_brake_drag_n(const PerformanceParams& p, real tas_mps, const Air& air, real deployed) {
  return deployed * p.cd0_speed_brake * 0.5f * air.density * tas_mps * tas_mps * p.wing_area_m2;
}

TMA_HD inline real drag_n(const PerformanceParams& p, AeroConfig cfg, real mass_kg, real tas_mps,
                          const Air& air, real climb_rad, real bank_rad) {
  return drag_n(p, cfg, mass_kg, tas_mps, air, control_trig(climb_rad, bank_rad));
}

TMA_HD inline real drag_n(const PerformanceParams& p, AeroConfig cfg, real mass_kg, real tas_mps, real h_m,
                          real climb_rad, real bank_rad) {
  return drag_n(p, cfg, mass_kg, tas_mps, isa_air(h_m), climb_rad, bank_rad);
}

} // namespace tma
