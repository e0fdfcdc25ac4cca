#pragma once
/// @file dynamics.hpp
/// @brief One step of the report's point-mass difference equations with wind (report eq.
/// hor), thrust from throttle (SPEC C6), coordinated-turn lift (SPEC C3) and OpenAP fuel flow.
#include <cmath>

#include "aircraft_state.hpp"
#include "drag.hpp"
#include "fuel_flow.hpp"
#include "hd.hpp"
#include "model_settings.hpp"
#include "performance_params.hpp"
#include "runway_frame.hpp"
#include "thrust.hpp"

namespace tma {

/// Aerodynamic configuration of an aircraft: an arrival close to its threshold and slow
/// enough flies with flaps, and with the gear down when low (SPEC defaults table).
TMA_HD inline AeroConfig aero_config_for(const ApproachConfigSettings& a, Role role,
                                         const RunwayFrame& arrival_runway,
                                         const AircraftState& s) {
  if (role != Role::Arrival || s.tas_mps >= a.tas_below_mps) return AeroConfig::Clean;
  const RunwayPoint p = to_runway_frame(arrival_runway, s.x_m, s.y_m);
  if (p.x_m * p.x_m + p.y_m * p.y_m > a.distance_m * a.distance_m) return AeroConfig::Clean;
  return s.z_m < a.gear_below_m ? AeroConfig::ApproachGearDown : AeroConfig::Approach;
}

/// What one step produced besides the new state.
struct StepResult {
  AircraftState next;
  real thrust_n;
  real fuel_kg;  ///< burned during the step
};

/// The part of a step the wind does not touch. The wind moves an aircraft over the ground
/// and nothing else: height, airspeed, heading and mass, and with them thrust, drag and fuel
/// flow, follow from the state's own (z, v, chi, m), the control and the aerodynamic
/// configuration. So every disturbance sample of a particle that flies in the same
/// configuration computes the same AirStep, and a backend may compute it once for all of
/// them (the GPU's rollout does, cuda_backend.cu).
struct AirStep {
  real z_m;            ///< next height
  real tas_mps;        ///< next true airspeed
  real chi_rad;        ///< next heading
  real mass_kg;        ///< next mass
  real air_east_mps;   ///< v cos(chi) cos(gamma): the east ground speed in calm air
  real air_north_mps;  ///< v sin(chi) cos(gamma)
  real thrust_n;
  real fuel_kg;        ///< burned during the step
};

/// The wind-free part of one step (report eq. hor) at a given thrust, with the speed brakes
/// out by `speed_brake` (0 to 1; PerformanceParams::cd0_speed_brake):
///   z += dt v sin gamma,  v += dt ((T - D)/m - g sin gamma),
///   chi += dt L sin(phi) / (m v) = dt g tan(phi) cos(gamma) / v,  m -= dt FF(T).
/// `air` is the ISA air at s.z_m. The fuel estimates call it with the thrust their inverse
/// dynamics solved for.
TMA_HD inline AirStep step_air_at_thrust(const PerformanceParams& p, AeroConfig cfg, const AircraftState& s,
                                         const Air& air, real thrust, real speed_brake, const ControlTrig& trig,
                                         real dt_s) {
  real drag = drag_n(p, cfg, s.mass_kg, s.tas_mps, air, trig);
  if (speed_brake > 0.0f) drag += speed_brake_drag_n(p, s.tas_mps, air, speed_brake);
  const real cos_g = trig.cos_climb;
  const real sin_g = trig.sin_climb;
  const real v = s.tas_mps > 1.0f ? s.tas_mps : 1.0f;
  const real fuel = dt_s * fuel_flow_kgps(p, thrust);
  AirStep a;
  a.z_m = s.z_m + dt_s * s.tas_mps * sin_g;
  a.tas_mps = s.tas_mps + dt_s * ((thrust - drag) / s.mass_kg - kG0 * sin_g);
  a.chi_rad = wrap_pi(s.chi_rad + dt_s * kG0 * trig.tan_bank * cos_g / v);
  a.mass_kg = s.mass_kg - fuel;
  a.air_east_mps = s.tas_mps * std::cos(s.chi_rad) * cos_g;
  a.air_north_mps = s.tas_mps * std::sin(s.chi_rad) * cos_g;
  a.thrust_n = thrust;
  a.fuel_kg = fuel;
  return a;
}

/// The wind-free part of one step under control c: thrust from its throttle (SPEC C6),
/// idle with the speed brakes out when the throttle is below 0 (Control).
TMA_HD inline AirStep step_air(const PerformanceParams& p, AeroConfig cfg, const AircraftState& s, const Control& c,
                               const ControlTrig& trig, real dt_s) {
  const Air air = isa_air(s.z_m);
  const ThrustLimits lim = thrust_limits(p, s.tas_mps, s.z_m, air);
  const real thrust = thrust_from_throttle(lim, engine_throttle(c));
  return step_air_at_thrust(p, cfg, s, air, thrust, speed_brake_deployed(c), trig, dt_s);
}

/// Completes a step with the wind w: x += dt (v cos chi cos gamma + u),
/// y += dt (v sin chi cos gamma + w_y) (report eq. hor).
TMA_HD inline StepResult step_with_wind(const AircraftState& s, const AirStep& a, Wind w, real dt_s) {
  StepResult r;
  r.next.x_m = s.x_m + dt_s * (a.air_east_mps + w.u_mps);
  r.next.y_m = s.y_m + dt_s * (a.air_north_mps + w.v_mps);
  r.next.z_m = a.z_m;
  r.next.tas_mps = a.tas_mps;
  r.next.chi_rad = a.chi_rad;
  r.next.mass_kg = a.mass_kg;
  r.thrust_n = a.thrust_n;
  r.fuel_kg = a.fuel_kg;
  return r;
}

/// Along-track acceleration in level, wings-level flight at throttle tau: (T - D) / m, from
/// one second of step_air. Divided by g it is the sine of the climb angle that holds the
/// speed (negative at idle: the idle descent angle).
TMA_HD inline real level_acceleration_mps2(const PerformanceParams& p, AeroConfig cfg, const AircraftState& s,
                                           real throttle) {
  const Control c{throttle, 0.0f, 0.0f};
  return step_air(p, cfg, s, c, control_trig(c), 1.0f).tas_mps - s.tas_mps;
}

/// Advances one aircraft by dt under control c and wind w (report eq. hor), thrust from
/// throttle (SPEC C6), coordinated-turn lift (SPEC C3) and OpenAP fuel flow.
TMA_HD inline StepResult step_dynamics(const PerformanceParams& p, AeroConfig cfg,
                                       const AircraftState& s, const Control& c, const ControlTrig& trig,
                                       Wind w, real dt_s) {
  return step_with_wind(s, step_air(p, cfg, s, c, trig, dt_s), w, dt_s);
}

TMA_HD inline StepResult step_dynamics(const PerformanceParams& p, AeroConfig cfg,
                                       const AircraftState& s, const Control& c, Wind w,
                                       real dt_s) {
  return step_dynamics(p, cfg, s, c, control_trig(c), w, dt_s);
}

} // namespace tma
