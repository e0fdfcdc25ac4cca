#pragma once
/// @file intercept_field.hpp
/// @brief Arrival guidance that joins the runway axis outside the landing gate, as real
/// approaches intercept the final approach course (issue 15, "guidance that lands").
///
/// The report's field (SPEC E4, flow_field.hpp) is made of circles through the threshold
/// tangent to the axis: a line meets the axis only at the threshold, so on the bounded
/// field's 15 km circles an arrival is within P_chi = 10 deg of the runway heading only in
/// the last 2.6 km, about 140 m up, under the 150 m floor: it cannot enter the landing
/// envelope by following the field, and loops. This field has three parts, runway frame
/// (SPEC C5: +x out along the final approach, inbound heading pi):
///
/// 1. Capture cone, |theta| <= capture_cone (theta = atan2(y, x) seen from the threshold,
///    x > 0): a localiser capture, heading offset from the inbound course
///    min(capture_gain |theta|, capture_max) towards the axis. With a gain of 3 a line's
///    angle falls as the square of its distance (theta ~ d^2: E4's gain of 2 gives theta ~
///    d), so a line that enters the cone at 12 deg, 25 km out, is within 3 deg of the axis
///    and 8 deg of the course at 10 km: inside the landing envelope.
/// 2. Elsewhere, the shortest path that ends on the axis at the join point J = (X_J, 0)
///    heading inbound, flown as a tangent to one of the two turn circles of radius R that
///    touch the axis at J, then round it (the final turn, Dubins' straight-then-turn). The
///    path of the two that is shorter is taken; it reaches the axis tangentially, so the
///    intercept angle is 0 (and it enters the capture cone before J anyway). An aircraft
///    beside the final approach is sent outbound on a downwind leg and turned back at J.
/// 3. Inside one of the turn circles (beside J, closer than 2 R to the axis), where neither
///    tangent exists on that side, the E4 circle through J (smaller than R): continuous with
///    part 2 on the circle itself.
/// The distance to go is along these paths plus X_J (parts 2, 3), or along the E4-like arc
/// to the threshold (part 1), so the descent and progress terms can use it as E5 does.
#include <cmath>

#include "angles.hpp"
#include "circle_path.hpp"
#include "hd.hpp"
#include "model_settings.hpp"
#include "runway_frame.hpp"

namespace tma {

/// Arc length to the origin along the SPEC E4 circle through p (E5: s = d |theta| / sin|theta|).
TMA_HD inline real e4_arc_length_m(real d_m, real abs_theta_rad) {
  if (abs_theta_rad <= 1e-4f) return d_m;
  const real sn = std::sin(abs_theta_rad);
  return d_m * abs_theta_rad / (sn > 1e-3f ? sn : 1e-3f);
}

/// Heading (runway frame) and distance to go of the intercept field at p.
TMA_HD inline void intercept_field_at(RunwayPoint p, const FlowFieldSettings& f, real& heading, real& distance_m) {
  const real d = std::sqrt(p.x_m * p.x_m + p.y_m * p.y_m);
  const real theta = fast_atan2(p.y_m, p.x_m);
  const real abs_theta = std::fabs(theta);
  if (p.x_m > 0.0f && abs_theta <= f.capture_cone_rad) {  // 1. localiser capture
    real offset = f.capture_gain * abs_theta;
    if (offset > f.capture_max_rad) offset = f.capture_max_rad;
    heading = wrap_pi(kPi + (theta >= 0.0f ? offset : -offset));
    distance_m = e4_arc_length_m(d, abs_theta);
    return;
  }
  // Relative to the join point: the turn circles are centred (0, +R) and (0, -R) there.
  const RunwayPoint q{p.x_m - f.join_distance_m, p.y_m};
  const real r = f.turn_radius_m;
  const real q2 = q.x_m * q.x_m + q.y_m * q.y_m;
  const bool outside_upper = q2 > 2.0f * r * q.y_m;   // |q - (0, R)| > R
  const bool outside_lower = q2 > -2.0f * r * q.y_m;  // |q - (0, -R)| > R
  if (outside_upper && outside_lower) {  // 2. the shorter tangent-and-turn
    const CirclePath up = circle_path(q, 1.0f, r);
    const CirclePath lo = circle_path(q, -1.0f, r);
    const CirclePath& best = up.length_m <= lo.length_m ? up : lo;
    heading = best.heading;
    distance_m = best.length_m + f.join_distance_m;
    return;
  }
  // 3. Inside a turn circle: the E4 circle through J (SPEC E4 in J's frame).
  const real theta_j = fast_atan2(q.y_m, q.x_m);
  heading = wrap_pi(2.0f * theta_j + kPi);
  distance_m = e4_arc_length_m(std::sqrt(q2), std::fabs(theta_j)) + f.join_distance_m;
}

} // namespace tma
