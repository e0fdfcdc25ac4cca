#include "reference_flight.hpp"

#include <algorithm>
#include <cmath>

#include "angles.hpp"
#include "control_trig.hpp"
#include "costs/approach_profile.hpp"
#include "dynamics.hpp"
#include "flight_envelope.hpp"
#include "flow_field.hpp"
#include "landing_envelope.hpp"
#include "path_stretch.hpp"
#include "smc_problem.hpp"

namespace tma {

namespace {

constexpr real kDt = 1.0f;
constexpr int kMaxSteps = 3600;
constexpr real kBankMaxRad = 25.0f * kDegToRad;

/// Bank that turns towards `want` at a rate proportional to the heading error (a 10 s time
/// constant), within 25 deg.
real bank_towards(real chi, real want, real tas_mps) {
  const real error = wrap_pi(want - chi);
  const real rate = error / 10.0f;  // rad/s wanted
  const real bank = std::atan(rate * tas_mps / 9.80665f);
  return std::clamp(bank, -kBankMaxRad, kBankMaxRad);
}

/// Advances s by one step of c, adding time, fuel and turning to r.
void fly(const PerformanceParams& perf, AeroConfig cfg, const Control& c, AircraftState& s, ReferenceFlight& r) {
  const StepResult next = step_dynamics(perf, cfg, s, c, Wind{}, kDt);
  r.turn_deg += std::fabs(static_cast<double>(wrap_pi(next.next.chi_rad - s.chi_rad))) * kRadToDeg;
  r.fuel_kg += next.fuel_kg;
  r.time_s += kDt;
  s = next.next;
}

}  // namespace

ReferenceFlight arrival_reference(const PerformanceParams& perf, const ModelSettings& model,
                                  const RunwayFrame& runway, const AircraftState& entry) {
  ModelSettings m = model;
  m.flow.kind = FlowKind::Intercept;  // the shortest flyable path, whatever the profile flies
  // The idle descent itself, whatever share of it the planner's profile descends at
  // (ReferenceProfileSettings::descent_fraction): from an entry below it, level until the
  // idle path comes down to it, then idle. The yardstick stays the fuel-optimal descent.
  m.profile.descent_fraction = 1.0f;
  const EnvelopeLimits e = phase_envelope(m.envelope, Role::Arrival);
  ReferenceFlight r;
  AircraftState s = entry;
  const ApproachProfile p = approach_profile_for(perf, m, s);  // the type's: once
  // Turns it can fly at 25 deg of bank at the speed it will turn at (its entry speed, or the
  // profile's if it enters faster: it slows to it long before its final turn), with 20 % to
  // spare for the following of the turn: a tighter final turn than that is overshot and
  // looped. At a recorded entry's 200 m/s the radius was 10.7 km, and the join point could
  // move out only 12 km in a 50 km TMA: too little to lose 5 km of height (SFO, 835 deg).
  const real v_turn = std::min(entry.tas_mps, std::max(p.entry_tas_mps, m.envelope.low_altitude_tas_max_mps));
  const real r_turn = 1.2f * v_turn * v_turn / (9.80665f * std::tan(kBankMaxRad));
  m.flow.turn_radius_m = std::max(m.flow.turn_radius_m, r_turn);
  const real join_limit = join_limit_m(runway, m.tma_radius_m, m.flow.turn_radius_m);
  for (int k = 0; k < kMaxSteps; ++k) {
    // The stretch, worked out afresh every 10 s as the planner's is every update.
    if (k % 10 == 0) {
      m.flow.extension_m = join_extension_m(to_runway_frame(runway, s.x_m, s.y_m), to_runway_heading(runway, s.chi_rad),
                                            s.z_m, s.tas_mps, p, m.flow, join_limit);
    }
    const FlowSample flow = flow_sample_at(runway, m.flow, s.x_m, s.y_m);
    if (in_landing_envelope(m.landing, runway, flow, s)) {
      r.reached = true;
      r.end_height_m = s.z_m;
      return r;
    }
    const AeroConfig cfg = aero_config_for(m.approach, Role::Arrival, runway, s);
    // Height onto the profile with a 20 s time constant, within the arrival's climb limits,
    // but never so steep that it flies faster than the profile's speed at idle with the
    // speed brakes as far out as the envelope allows (none in the report's formulation):
    // energy above that stays in height (it is dissipated on the level segment) rather
    // than turning into speed that drag cannot take off before the gate.
    const real s_next = flow.distance_m - s.tas_mps * kDt;
    const real dz = profile_height_m(p, s_next) - s.z_m;
    real climb = std::clamp(std::atan2(dz, 20.0f * s.tas_mps), e.climb_min_rad, e.climb_max_rad);
    const real want_accel = std::clamp((profile_tas_mps(p, s_next) - s.tas_mps) / 10.0f, -1.0f, 1.0f);
    const real a_idle = level_acceleration_mps2(perf, cfg, s, 0.0f);
    const real a_braked = e.throttle_min < 0.0f ? level_acceleration_mps2(perf, cfg, s, e.throttle_min) : a_idle;
    const real sin_hold = (a_braked - want_accel) / 9.80665f;
    if (sin_hold > -1.0f && sin_hold < 1.0f) climb = std::clamp(climb, std::asin(sin_hold), e.climb_max_rad);
    // The level acceleration that gives the wanted one on this climb angle: idle thrust
    // and as much speed brake as that takes, or the thrust that holds the speed when
    // slower than the profile wants.
    const real need = want_accel + 9.80665f * std::sin(climb);
    real tau = 0.0f;
    if (s.tas_mps < profile_tas_mps(p, s_next) - 1.0f) {
      const real a1 = level_acceleration_mps2(perf, cfg, s, 1.0f);
      tau = a1 > a_idle ? std::clamp((9.80665f * std::sin(climb) - a_idle) / (a1 - a_idle), 0.0f, 1.0f) : 0.0f;
    } else if (need < a_idle && a_braked < a_idle) {
      tau = e.throttle_min * std::clamp((a_idle - need) / (a_idle - a_braked), 0.0f, 1.0f);
    }
    const Control c{tau, bank_towards(s.chi_rad, flow_heading_local(runway, flow), s.tas_mps), climb};
    fly(perf, cfg, c, s, r);
  }
  return r;
}

ReferenceFlight departure_reference(const PerformanceParams& perf, const ModelSettings& model,
                                    const AircraftState& start, real desired_bearing_rad, real target_alt_m,
                                    real target_tas_mps) {
  const EnvelopeLimits e = phase_envelope(model.envelope, Role::Departure);
  const real exit_x = model.tma_radius_m * std::cos(desired_bearing_rad);
  const real exit_y = model.tma_radius_m * std::sin(desired_bearing_rad);
  ReferenceFlight r;
  AircraftState s = start;
  for (int k = 0; k < kMaxSteps; ++k) {
    if (s.x_m * s.x_m + s.y_m * s.y_m >= model.tma_radius_m * model.tma_radius_m) {
      r.reached = true;
      r.end_height_m = s.z_m;
      return r;
    }
    real v_target = target_tas_mps;
    if (e.low_altitude_speed_limit && s.z_m < e.low_altitude_ceiling_m) {
      v_target = std::min(v_target, e.low_altitude_tas_max_mps);
    }
    const real want_accel = std::clamp((v_target - s.tas_mps) / 20.0f, -1.0f, 1.0f);
    Control c{1.0f, bank_towards(s.chi_rad, fast_atan2(exit_y - s.y_m, exit_x - s.x_m), s.tas_mps), 0.0f};
    const real a_max = level_acceleration_mps2(perf, AeroConfig::Clean, s, 1.0f);
    if (s.z_m < target_alt_m) {
      // Maximum thrust; what it gives beyond the wanted acceleration climbs.
      const real sin_climb = std::clamp((a_max - want_accel) / 9.80665f, 0.0f, std::sin(e.climb_max_rad));
      const real to_level = (target_alt_m - s.z_m) / (s.tas_mps * kDt);
      c.climb_rad = std::min(std::asin(sin_climb), std::atan(to_level));
    } else {
      const real a_idle = level_acceleration_mps2(perf, AeroConfig::Clean, s, 0.0f);
      c.throttle = a_max > a_idle ? std::clamp((want_accel - a_idle) / (a_max - a_idle), 0.0f, 1.0f) : 1.0f;
    }
    c.climb_rad = std::max(c.climb_rad, e.climb_min_rad);
    fly(perf, AeroConfig::Clean, c, s, r);
  }
  return r;
}

} // namespace tma
