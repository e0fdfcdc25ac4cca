#pragma once
/// @file landing_envelope.hpp
/// @brief Whether an arrival has entered the landing envelope (SPEC E6, report eqs TO_init).
#include <cmath>

#include "aircraft_state.hpp"
#include "flow_field.hpp"
#include "hd.hpp"
#include "model_settings.hpp"
#include "runway_frame.hpp"

namespace tma {

/// True when the aircraft satisfies all five landing conditions in the runway frame:
/// radius, cone (atan2 so the mirror sector behind the runway is excluded), glide angle,
/// heading towards the runway and speed.
/// From the flow sample at the aircraft's position (computed once per step).
TMA_HD inline bool in_landing_envelope(const LandingEnvelope& env, const RunwayFrame& f, const FlowSample& flow,
                                       const AircraftState& s) {
  if (flow.direct_m > env.radius_m) return false;
  if (std::fabs(fast_atan2(flow.at.y_m, flow.at.x_m)) > env.cone_rad) return false;
  if (std::fabs(fast_atan2(s.z_m, flow.distance_m) - env.glide_rad) > env.glide_tol_rad) return false;
  if (std::fabs(wrap_pi(to_runway_heading(f, s.chi_rad) - kPi)) > env.cone_rad) return false;
  return s.tas_mps <= env.tas_max_mps;
}

TMA_HD inline bool in_landing_envelope(const LandingEnvelope& env, const RunwayFrame& f,
                                       real flow_max_radius_m, const AircraftState& s) {
  return in_landing_envelope(env, f, flow_sample_at(f, flow_max_radius_m, s.x_m, s.y_m), s);
}

TMA_HD inline bool in_landing_envelope(const LandingEnvelope& env, const RunwayFrame& f,
                                       const FlowFieldSettings& field, const AircraftState& s) {
  return in_landing_envelope(env, f, flow_sample_at(f, field, s.x_m, s.y_m), s);
}

} // namespace tma
