#pragma once
/// @file flow_field.hpp
/// @brief The arrival flow field and the glide angle along it (SPEC E4, E5; report eq. flow).
#include <cmath>

#include "angles.hpp"
#include "hd.hpp"
#include "runway_frame.hpp"

namespace tma {

/// Flow-field heading in the runway frame at (x, y): chi_hat = 2 theta + pi, theta =
/// atan2(y, x) (SPEC E4). The field lines are circles through the threshold tangent to the
/// approach axis.
TMA_HD inline real flow_heading_runway(RunwayPoint p) {
  return wrap_pi(2.0f * std::atan2(p.y_m, p.x_m) + kPi);
}

/// Flow-field heading in the local frame.
TMA_HD inline real flow_heading(const RunwayFrame& f, real x_m, real y_m) {
  return wrap_pi(flow_heading_runway(to_runway_frame(f, x_m, y_m)) + f.axis_chi_rad);
}

/// Distance to go along the flow arc: s = d |theta| / sin|theta|, s = d at theta = 0
/// (SPEC E5). Behind the runway (theta -> pi) the arc length grows without bound; it is
/// capped where sin|theta| falls below 1e-3.
TMA_HD inline real flow_distance_to_go_m(RunwayPoint p) {
  const real d = std::sqrt(p.x_m * p.x_m + p.y_m * p.y_m);
  const real theta = std::fabs(std::atan2(p.y_m, p.x_m));
  if (theta < 1e-4f) return d;
  real s = std::sin(theta);
  s = s > 1e-3f ? s : 1e-3f;
  return d * theta / s;
}

/// Glide angle to the threshold along the flow arc: beta = atan2(z, s) (SPEC E5).
TMA_HD inline real flow_glide_angle(RunwayPoint p, real z_m) {
  return std::atan2(z_m, flow_distance_to_go_m(p));
}

} // namespace tma
