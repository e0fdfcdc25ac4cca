#pragma once
/// @file flight_envelope.hpp
/// @brief Unary constraints: flight envelope and minimum mass (report section "Constraint
/// Handling"). Each check returns whether the constraint holds; how the optimiser treats a
/// violation (zero weight) is its own choice (STYLE 5).
#include <cmath>

#include "aircraft_state.hpp"
#include "hd.hpp"
#include "model_settings.hpp"
#include "problem.hpp"

namespace tma {

/// Bits saying which unary constraint failed (0 = none).
enum UnaryViolation : unsigned {
  kViolAltitude = 1u << 0,
  kViolSpeed = 1u << 1,
  kViolMass = 1u << 2,
  kViolControl = 1u << 3,
};

/// Every unary bit: once one is set in a rollout, the aircraft's predicted trajectory
/// stops there (rollout.hpp).
constexpr unsigned kViolUnary = kViolAltitude | kViolSpeed | kViolMass | kViolControl;

/// Largest TAS allowed at a height (the 250 kt rule below 10,000 ft is a setting).
TMA_HD inline real tas_max_at(const EnvelopeLimits& e, real z_m) {
  if (e.low_altitude_speed_limit && z_m < e.low_altitude_ceiling_m) {
    return e.low_altitude_tas_max_mps < e.tas_max_mps ? e.low_altitude_tas_max_mps : e.tas_max_mps;
  }
  return e.tas_max_mps;
}

/// State constraints z_min <= z <= z_max, v_min <= v <= v_max(z), m >= OEW.
TMA_HD inline unsigned check_state_envelope(const EnvelopeLimits& e, const AircraftState& s,
                                            real oew_kg) {
  unsigned v = 0;
  if (!(s.z_m >= e.z_min_m && s.z_m <= e.z_max_m)) v |= kViolAltitude;
  // A small tolerance keeps an aircraft flying exactly at the 250 kt limit legal in float32.
  if (!(s.tas_mps >= e.tas_min_mps && s.tas_mps <= tas_max_at(e, s.z_m) + 0.05f)) v |= kViolSpeed;
  if (!(s.mass_kg >= oew_kg)) v |= kViolMass;
  return v;
}

/// The limits of one phase of flight: an arrival's climb angle capped at
/// arrival_climb_max_rad and its throttle floored at the speed brakes' limit, a departure's
/// climb angle floored at departure_climb_min_rad (issue 15).
TMA_HD inline EnvelopeLimits phase_envelope(const EnvelopeLimits& e, Role role) {
  EnvelopeLimits out = e;
  if (role == Role::Arrival) {
    out.climb_max_rad = std::fmin(e.climb_max_rad, e.arrival_climb_max_rad);
    out.throttle_min = -e.arrival_speed_brake_max;
  } else {
    out.climb_min_rad = std::fmax(e.climb_min_rad, e.departure_climb_min_rad);
  }
  return out;
}

/// The limits one aircraft's plan is drawn and checked within this update: its phase's,
/// unless its task lifts them (AircraftTask::climb_recovery).
TMA_HD inline EnvelopeLimits task_envelope(const EnvelopeLimits& e, const AircraftTask& t) {
  return t.climb_recovery != 0 ? e : phase_envelope(e, t.role);
}

/// The state limits of one aircraft's plan: an aircraft that starts faster than its speed
/// limit (a report of 260 kt below 10,000 ft, or one pushed over it) may fly as fast as it
/// starts and no faster. Without this every plan of it failed at its first step, the
/// fallback's ranking had nothing to choose by, and it took whichever plan came first: an
/// arrival on a missed approach (config/service/test/short_mixed.yaml) accelerated to
/// 183 m/s and descended into the ground.
TMA_HD inline EnvelopeLimits task_state_envelope(const EnvelopeLimits& e, const AircraftTask& t) {
  if (!(t.initial.tas_mps > tas_max_at(e, t.initial.z_m))) return e;
  EnvelopeLimits r = e;
  r.tas_max_mps = std::fmax(e.tas_max_mps, t.initial.tas_mps);
  r.low_altitude_tas_max_mps = std::fmax(e.low_altitude_tas_max_mps, t.initial.tas_mps);
  return r;
}

/// Control constraints: throttle in [throttle_min, 1] (T between idle and maximum, SPEC C6,
/// and below 0 the speed brakes, Control), |bank| <= bank_max, climb within
/// [climb_min, climb_max].
TMA_HD inline unsigned check_control_envelope(const EnvelopeLimits& e, const Control& c) {
  const bool ok = c.throttle >= e.throttle_min && c.throttle <= 1.0f && c.bank_rad >= -e.bank_max_rad &&
                  c.bank_rad <= e.bank_max_rad && c.climb_rad >= e.climb_min_rad &&
                  c.climb_rad <= e.climb_max_rad;
  return ok ? 0u : kViolControl;
}

} // namespace tma
