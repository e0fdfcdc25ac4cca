#pragma once
/// @file aircraft_state.hpp
/// @brief The report's per-aircraft state (n = 6) and control (m = 3) vectors, SI units.
#include "constants.hpp"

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
struct Control {
  real throttle = 0;  ///< tau: T = T_idle + tau (T_max - T_idle)
  real bank_rad = 0;  ///< phi > 0 turns left (SPEC C3)
  real climb_rad = 0; ///< flight-path angle gamma
};

/// Whether an aircraft is landing or taking off.
enum class Role : int { Arrival = 0, Departure = 1 };

/// Horizontal wind, u east and v north (SPEC C4).
struct Wind {
  real u_mps = 0;
  real v_mps = 0;
};

} // namespace tma
