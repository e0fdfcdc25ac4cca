#pragma once
/// @file circle_path.hpp
/// @brief The tangent-and-turn path from a point to the origin of a frame, arriving along
/// -x: the bounded report field's limit circles (flow_field.hpp) and the intercept field's
/// final turn (intercept_field.hpp) both fly it.
#include <cmath>

#include "angles.hpp"
#include "hd.hpp"
#include "runway_frame.hpp"

namespace tma {

/// Largest rounding error of the bounded field's arc angle: 1 mrad, 15 m of arc at
/// R_max = 15 km, thousands of times float's error there.
constexpr real kSweepRoundingRad = 1e-3f;

/// A path from a point to the origin of its frame that ends along -x: the tangent from the
/// point to the circle of radius r centred (0, side r) (side +1: flown clockwise, -1:
/// counter-clockwise), then round that circle to the origin.
struct CirclePath {
  real heading;   ///< of the tangent, in the frame
  real length_m;  ///< tangent plus arc
};

/// The path before its heading is taken: the tangent's direction as a unit vector, and the
/// length. The intercept field compares two paths' lengths and needs the heading of one.
struct CircleTangent {
  real ex, ey;    ///< unit vector along the tangent, in the frame
  real length_m;  ///< tangent plus arc
};

/// The point must lie outside the circle (|P - C| > r); on the circle the tangent is empty.
TMA_HD inline CircleTangent circle_tangent(RunwayPoint p, real side, real r) {
  // |P - C|^2 = d^2 - 2 side r y + r^2 >= r^2, so a tangent exists; everything below is
  // vector algebra, with an atan2 only for the two angles.
  const real cy = side * r;
  const real dx = -p.x_m, dy = cy - p.y_m;  // P to C
  const real dc = std::sqrt(dx * dx + dy * dy);
  const real tangent_len = std::sqrt(std::fmax(dc * dc - r * r, 0.0f));
  // The tangent direction: the unit vector to C turned by alpha towards the side of travel,
  // sin(alpha) = R / |P - C| and cos(alpha) = tangent / |P - C|.
  const real inv = 1.0f / dc;
  const real ux = dx * inv, uy = dy * inv;
  const real cos_a = tangent_len * inv, sin_a = side * r * inv;
  const real ex = ux * cos_a - uy * sin_a;
  const real ey = ux * sin_a + uy * cos_a;
  // Arc from the tangent point T to the origin, in the direction of travel: the angle
  // from T - C round to O - C = (0, -side R), in [0, 2 pi).
  const real vx = p.x_m + tangent_len * ex;
  const real vy = p.y_m + tangent_len * ey - cy;
  real sweep = fast_atan2(vx, -side * vy);
  if (sweep < 0.0f) sweep += kTwoPi;
  // In the half plane each circle serves, the arc never wraps round: a tangent point just
  // past the origin would need the aircraft on the other side of the axis. Only on the
  // axis itself (y = 0, the final approach) is the tangent point the origin, and there
  // rounding can put it past, adding a whole turn (2 pi R, 94 km at 15 km) to the distance
  // to go. Such a sweep is 0.
  if (sweep > kTwoPi - kSweepRoundingRad) sweep = 0.0f;
  return {ex, ey, tangent_len + r * sweep};
}

TMA_HD inline real circle_tangent_heading(const CircleTangent& t) { return fast_atan2(t.ey, t.ex); }

TMA_HD inline CirclePath circle_path(RunwayPoint p, real side, real r) {
  const CircleTangent t = circle_tangent(p, side, r);
  return {circle_tangent_heading(t), t.length_m};
}

} // namespace tma
