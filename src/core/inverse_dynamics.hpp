#pragma once
/// @file inverse_dynamics.hpp
/// @brief The point-mass step (dynamics.hpp, report eq. hor) solved backwards: the climb
/// angle, bank, thrust and wind that carry one state to the next in one step. Each function
/// inverts one line of step_air / step_with_wind, so the fuel estimates (report section
/// "Fuel Estimate 1/2") use the model itself rather than a second copy of it.
#include <cmath>

#include "aircraft_state.hpp"
#include "atmosphere.hpp"
#include "control_trig.hpp"
#include "drag.hpp"
#include "hd.hpp"
#include "performance_params.hpp"

namespace tma {

/// Climb angle from z += dt v sin(gamma) (report "Fuel Estimate 1", gamma equation). A height
/// change larger than v dt (a recording glitch, or a speed far too low) has no angle: the sine
/// is clamped to [-1, 1] so the result stays finite.
TMA_HD inline real climb_for_height_change_rad(real dz_m, real tas_mps, real dt_s) {
  real sine = dz_m / (dt_s * tas_mps);
  sine = sine > 1.0f ? 1.0f : (sine < -1.0f ? -1.0f : sine);
  return std::asin(sine);
}

/// Bank from chi += dt g tan(phi) cos(gamma) / v (SPEC C3, step_air). The report's
/// "Fuel Estimate 2" phi = atan(dchi v / (g dt)) drops cos(gamma); the model keeps it, and
/// at the climb angles of a TMA (|gamma| < 10 deg) the two differ by under 1.5 %.
TMA_HD inline real bank_for_heading_change_rad(real dchi_rad, real tas_mps, real climb_rad, real dt_s) {
  return std::atan(dchi_rad * tas_mps / (kG0 * dt_s * std::cos(climb_rad)));
}

/// Thrust from v += dt ((T - D) / m - g sin(gamma)) (report "Fuel Estimate 1", T equation):
/// T = m (v1 - v0) / dt + D + m g sin(gamma), with the drag of the state s (speed v0 =
/// s.tas_mps, height, mass) in the turn and climb of the step.
TMA_HD inline real thrust_for_speed_change_n(const PerformanceParams& p, AeroConfig cfg, const AircraftState& s,
                                             real next_tas_mps, real climb_rad, real bank_rad, real dt_s) {
  const real drag = drag_n(p, cfg, s.mass_kg, s.tas_mps, isa_air(s.z_m), control_trig(climb_rad, bank_rad));
  return s.mass_kg * (next_tas_mps - s.tas_mps) / dt_s + drag + s.mass_kg * kG0 * std::sin(climb_rad);
}

/// The wind that closes the horizontal position of a step flown on the heading of its
/// start: x += dt (v cos chi cos gamma + w_x), y += dt (v sin chi cos gamma + w_y)
/// (report "Fuel Estimate 1", w_x and w_y equations; step_with_wind).
TMA_HD inline Wind wind_for_position_change(real dx_m, real dy_m, real tas_mps, real chi_rad, real climb_rad,
                                           real dt_s) {
  const real air = tas_mps * std::cos(climb_rad);
  return Wind{dx_m / dt_s - air * std::cos(chi_rad), dy_m / dt_s - air * std::sin(chi_rad)};
}

} // namespace tma
