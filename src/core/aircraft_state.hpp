#pragma once
/// @file aircraft_state.hpp
/// @brief The report's per-aircraft state (n = 6) and control (m = 3) vectors, SI units.
#include "constants.hpp"
#include "hd.hpp"

namespace tma {

/// State of one aircraft in the local frame (SPEC C1: x east, y north, z up, metres).
struct AircraftState {
  real x_m = 0;      ///< east of the ARP
  real y_m = 0;      ///< north of the ARP
  real z_m = 0;      ///< height above field elevation
  real tas_mps = 0;  ///< true airspeed v_s
  real chi_rad = 0;  ///< heading, CCW from east (SPEC C2)
  real mass_kg = 0;  ///< total mass
};

/// Controls held over one step (SPEC C6: thrust as a throttle in [0, 1]).
///
/// Speed brakes extend the throttle below 0 rather than adding a fourth control: a plan
/// never wants thrust above idle and the brakes out together, so one number carries both and
/// the optimiser's plans keep their size. tau in [0, 1] is SPEC C6's throttle; tau in [-1, 0)
/// is idle thrust with the speed brakes out by -tau of their travel. Plans use the range below
/// 0 only where the envelope allows it (EnvelopeLimits::arrival_speed_brake_max; the report's
/// formulation keeps [0, 1]).
struct Control {
  real throttle = 0;  ///< tau: T = T_idle + tau (T_max - T_idle) for tau >= 0
  real bank_rad = 0;  ///< phi > 0 turns left (SPEC C3)
  real climb_rad = 0; ///< flight-path angle gamma
};

/// The engines' share of a control: SPEC C6's throttle in [0, 1] (idle while braking). A
/// throttle of -0 stays -0: the lockstep tests compare trajectories bit for bit.
TMA_HD inline real engine_throttle(const Control& c) { return c.throttle >= 0.0f ? c.throttle : 0.0f; }

/// How far the speed brakes are out, 0 to 1 (Control::throttle below 0).
TMA_HD inline real speed_brake_deployed(const Control& c) {
  return c.throttle < 0.0f ? (c.throttle > -1.0f ? -c.throttle : 1.0f) : 0.0f;
}

/// Whether an aircraft is landing or taking off.
enum class Role : int { Arrival = 0, Departure = 1 };

/// Horizontal wind, u east and v north (SPEC C4).
struct Wind {
  real u_mps = 0;
  real v_mps = 0;
};

} // namespace tma
