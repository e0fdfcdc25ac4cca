#pragma once
/// @file model_probe_body.hpp
/// @brief The probe itself, host-device, included by the .cu (device) and the .cpp (host).
#include "core/costs/arrival_heading.hpp"
#include "core/costs/departure_altitude.hpp"
#include "core/costs/departure_bearing.hpp"
#include "core/costs/descent_angle.hpp"
#include "core/costs/speed.hpp"
#include "core/dynamics.hpp"
#include "core/flight_envelope.hpp"
#include "core/landing_envelope.hpp"
#include "model_probe.hpp"

namespace tma::gpu_test {

TMA_HD inline ProbeOutput probe_one(const PerformanceParams& p, const ModelSettings& m, const RunwayFrame& f,
                                    const ProbeInput& in) {
  ProbeOutput o;
  const AeroConfig cfg = aero_config_for(m.approach, Role::Arrival, f, in.state);
  const StepResult r = step_dynamics(p, cfg, in.state, in.control, in.wind, m.dt_s);
  o.next = r.next;
  const ThrustLimits lim = thrust_limits(p, in.state.tas_mps, in.state.z_m);
  o.thrust_idle_n = lim.idle_n;
  o.thrust_max_n = lim.max_n;
  o.drag_n = drag_n(p, cfg, in.state.mass_kg, in.state.tas_mps, in.state.z_m, in.control.climb_rad, in.control.bank_rad);
  o.fuel_kgps = fuel_flow_kgps(p, r.thrust_n);
  const FlowSample fs = flow_sample_at(f, m.flow, in.state.x_m, in.state.y_m);
  o.flow_heading = fs.heading;
  o.flow_distance_m = fs.distance_m;
  o.heading_score = arrival_heading_score(f, fs, in.state.chi_rad, m.scales.heading_rad);
  o.descent_score = descent_angle_score(fs, in.state.z_m, m.landing.glide_rad, m.scales.descent_rad);
  o.bearing_score = departure_bearing_score(in.state.x_m, in.state.y_m, in.desired_bearing_rad);
  o.speed_score = speed_score(in.state.tas_mps, 128.6f, m.scales.speed_mps);
  o.altitude_score = departure_altitude_score(r.next.z_m, in.state.z_m, 10000.0f, 1, 300.0f, 180.0f);
  o.landed = in_landing_envelope(m.landing, f, fs, in.state) ? 1 : 0;
  o.envelope = check_state_envelope(m.envelope, r.next, p.oew_kg);
  return o;
}

} // namespace tma::gpu_test
