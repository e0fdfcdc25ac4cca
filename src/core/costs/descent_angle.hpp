#pragma once
/// @file descent_angle.hpp
/// @brief J^A_2 per step: glide angle along the flow arc against the nominal descent angle
/// beta_f (report term E with SPEC E5), scaled by a stated angle (SPEC E8, default 10 deg).
#include <cmath>

#include "../angles.hpp"
#include "../flow_field.hpp"
#include "../hd.hpp"

namespace tma {

/// From the flow sample at the aircraft's position (computed once per step).
TMA_HD inline real descent_angle_score(const FlowSample& flow, real z_m, real glide_rad, real scale_rad) {
  const real beta = fast_atan2(z_m, flow.distance_m);
  const real j = 1.0f - std::fabs(beta - glide_rad) / scale_rad;
  return j < 0.0f ? 0.0f : j;  // beyond the scale every angle is equally bad
}

TMA_HD inline real descent_angle_score(const RunwayFrame& f, real flow_max_radius_m, real x_m, real y_m,
                                       real z_m, real glide_rad, real scale_rad) {
  const real beta = flow_glide_angle(to_runway_frame(f, x_m, y_m), flow_max_radius_m, z_m);
  const real j = 1.0f - std::fabs(beta - glide_rad) / scale_rad;
  return j < 0.0f ? 0.0f : j;  // beyond the scale every angle is equally bad
}

} // namespace tma
