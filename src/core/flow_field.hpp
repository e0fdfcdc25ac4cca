#pragma once
/// @file flow_field.hpp
/// @brief The arrival flow field and the glide angle along it (SPEC E4, E5; report eq. flow),
/// with a bounded turn radius.
///
/// SPEC E4's field lines are circles through the threshold tangent to the approach axis:
/// chi_hat = 2 theta + pi, theta = atan2(y, x) in the runway frame. A point at (x, y) lies on
/// the circle of centre (0, r), r = (x^2 + y^2) / (2 y). Behind the runway r grows without
/// bound, and on the axis behind it (theta = pi) the field points straight away from the
/// airport: an arrival entering there follows it out of the TMA for ever (measured: the
/// report's due-west arrival never came back in 2,000 s). So the field keeps E4 wherever
/// |r| <= R_max and, outside the two limit circles of radius R_max (centres (0, +-R_max)),
/// points along the tangent from the aircraft to the limit circle on its side, then around
/// that circle to the threshold. On the boundary the two agree (continuous), R_max = 0
/// means unbounded (pure E4), and on the approach axis in front both give chi_hat = pi.
#include <cmath>

#include "angles.hpp"
#include "hd.hpp"
#include "runway_frame.hpp"

namespace tma {

/// Heading and distance to go of the field at one point, runway frame.
struct FlowSample {
  real heading;      ///< chi_hat in the runway frame
  real distance_m;   ///< s, along the field line to the threshold (SPEC E5)
  real direct_m;     ///< d, straight-line distance to the threshold
  RunwayPoint at;    ///< where it was taken, runway frame (theta = atan2(y, x) when needed)
};

/// Largest rounding error of the bounded field's arc angle: 1 mrad, 15 m of arc at
/// R_max = 15 km, thousands of times float's error there.
constexpr real kSweepRoundingRad = 1e-3f;

/// Evaluates the field at p (runway frame). `max_radius_m` <= 0 means pure SPEC E4.
TMA_HD inline FlowSample flow_sample(RunwayPoint p, real max_radius_m) {
  const real d2 = p.x_m * p.x_m + p.y_m * p.y_m;
  const real d = std::sqrt(d2);
  const bool bounded = max_radius_m > 0.0f && d2 > 2.0f * max_radius_m * std::fabs(p.y_m);
  if (!bounded) {
    // SPEC E4 and E5: chi_hat = 2 theta + pi, s = d |theta| / sin|theta|.
    const real theta = fast_atan2(p.y_m, p.x_m);
    const real at = std::fabs(theta);
    real s = d;
    if (at > 1e-4f) {
      const real sn = std::sin(at);
      s = d * at / (sn > 1e-3f ? sn : 1e-3f);
    }
    return {wrap_pi(2.0f * theta + kPi), s, d, p};
  }
  // Outside the limit circle on the aircraft's side (the +y side on the axis itself):
  // clockwise around C = (0, +R) for y >= 0, counter-clockwise around (0, -R) for y < 0.
  // The point is outside that circle (|P - C|^2 = d^2 - 2 R |y| + R^2 > R^2), so a tangent
  // exists; everything below is vector algebra, with an atan2 only for the two angles.
  const real side = p.y_m >= 0.0f ? 1.0f : -1.0f;
  const real r = max_radius_m;
  const real cy = side * r;
  const real dx = -p.x_m, dy = cy - p.y_m;  // P to C
  const real dc = std::sqrt(dx * dx + dy * dy);
  const real tangent_len = std::sqrt(dc * dc - r * r);
  // The tangent direction: the unit vector to C turned by alpha towards the side of travel,
  // sin(alpha) = R / |P - C| and cos(alpha) = tangent / |P - C|.
  const real inv = 1.0f / dc;
  const real ux = dx * inv, uy = dy * inv;
  const real cos_a = tangent_len * inv, sin_a = side * r * inv;
  const real ex = ux * cos_a - uy * sin_a;
  const real ey = ux * sin_a + uy * cos_a;
  // Arc from the tangent point T to the threshold, in the direction of travel: the angle
  // from T - C round to O - C = (0, -side R), in [0, 2 pi).
  const real vx = p.x_m + tangent_len * ex;
  const real vy = p.y_m + tangent_len * ey - cy;
  real sweep = fast_atan2(vx, -side * vy);
  if (sweep < 0.0f) sweep += kTwoPi;
  // In the half plane each circle serves, the arc never wraps round: a tangent point just
  // past the threshold would need the aircraft on the other side of the axis. Only on the
  // axis itself (y = 0, the final approach) is the tangent point the threshold, and there
  // rounding can put it past, adding a whole turn (2 pi R, 94 km) to the distance to go.
  // Such a sweep is 0.
  if (sweep > kTwoPi - kSweepRoundingRad) sweep = 0.0f;
  return {fast_atan2(ey, ex), tangent_len + r * sweep, d, p};
}

/// Flow-field heading in the local frame from a sample.
TMA_HD inline real flow_heading_local(const RunwayFrame& f, const FlowSample& s) {
  return wrap_pi(s.heading + f.axis_chi_rad);
}

/// The sample at a local-frame position.
TMA_HD inline FlowSample flow_sample_at(const RunwayFrame& f, real max_radius_m, real x_m, real y_m) {
  return flow_sample(to_runway_frame(f, x_m, y_m), max_radius_m);
}

/// Flow-field heading in the local frame.
TMA_HD inline real flow_heading(const RunwayFrame& f, real max_radius_m, real x_m, real y_m) {
  return wrap_pi(flow_sample(to_runway_frame(f, x_m, y_m), max_radius_m).heading + f.axis_chi_rad);
}

/// Distance to go along the field line (SPEC E5).
TMA_HD inline real flow_distance_to_go_m(RunwayPoint p, real max_radius_m) {
  return flow_sample(p, max_radius_m).distance_m;
}

/// Glide angle to the threshold along the field line: beta = atan2(z, s) (SPEC E5).
TMA_HD inline real flow_glide_angle(RunwayPoint p, real max_radius_m, real z_m) {
  return fast_atan2(z_m, flow_distance_to_go_m(p, max_radius_m));
}

} // namespace tma
