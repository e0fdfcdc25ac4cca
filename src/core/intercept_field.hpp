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
/// 1. Capture cone, between the threshold and J, |theta| <= capture_cone (theta = atan2(y,
///    x) seen from the threshold, x > 0): a localiser capture, heading offset from the
///    inbound course min(capture_gain |theta|, capture_max) towards the axis. With a gain
///    of 3 a line's angle falls as the square of its distance (theta ~ d^2: E4's gain of 2
///    gives theta ~ d), so a line that enters the cone at 12 deg is within a few deg of the
///    axis and the course by the gate: inside the landing envelope.
/// 2. Elsewhere, the shortest path that ends on the axis at the join point J = (X_J, 0)
///    heading inbound, flown as a tangent to one of the two turn circles of radius R that
///    touch the axis at J, then round it (the final turn, Dubins' straight-then-turn). The
///    path of the two that is shorter is taken; it reaches the axis tangentially, so the
///    intercept angle is 0. An aircraft beside the final approach is sent outbound on a
///    downwind leg and turned back at J; one in front of J, near the axis, flies straight
///    at the final turn's end and turns onto the axis there (a direct-to-final).
/// 3. Inside one of the turn circles (beside J, closer than 2 R to the axis), where neither
///    tangent exists on that side, the E4 circle through J (smaller than R): continuous with
///    part 2 on the circle itself. Beyond J only circles of kFinalTurnMinRadius R or more
///    (the final turn); inside them, close to J and the axis, the capture of part 1.
/// Beyond J the capture cone gives way to parts 2 and 3: the cone covers the outer half of
/// the final turn (at J 14 km and R 3 km the circle's east side is 10 deg off the axis),
/// and there it asked for a 30 deg intercept across an aircraft's turn: the heading jumped
/// by up to 90 deg, and arrivals from behind the runway cut the corner, crossed the axis at
/// 40-60 deg and S-turned back (measured).
/// The distance to go is along these paths plus X_J (parts 2, 3), or along the E4-like arc
/// to the threshold (part 1), so the descent and progress terms can use it as E5 does.
///
/// A stretched path (path_stretch.hpp) moves J out by `extension_m` for one arrival: parts
/// 2 and 3 use the moved J, the cone of part 1 stays inside the nominal one, and between
/// the two the final approach course is a corridor of `corridor_halfwidth_m` either side of
/// the axis that captures as the cone does (a plan that rounds the moved J inside its
/// horizon is then on course, not sent back out to J).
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

/// Part 2: the shorter of the two tangent-and-turn paths from q (J's frame, outside both
/// turn circles) to J heading inbound, then `join_m` along the axis.
TMA_HD inline void tangent_and_turn(RunwayPoint q, const FlowFieldSettings& f, real join_m, real& heading,
                                    real& distance_m) {
  const CircleTangent up = circle_tangent(q, 1.0f, f.turn_radius_m);
  const CircleTangent lo = circle_tangent(q, -1.0f, f.turn_radius_m);
  const CircleTangent& best = up.length_m <= lo.length_m ? up : lo;
  heading = circle_tangent_heading(best);  // of the shorter one only: an atan2 saved a step
  distance_m = best.length_m + join_m;
}

/// Inside a turn circle beyond J, E4 circles through J at least this many times R are the
/// final turn; tighter ones (close to J and the axis) are left to the capture.
constexpr real kFinalTurnMinRadius = 0.75f;

/// Heading along the E4 circle through J at q (J's frame): SPEC E4 in J's frame.
TMA_HD inline real e4_heading_through_join(RunwayPoint q) { return wrap_pi(2.0f * fast_atan2(q.y_m, q.x_m) + kPi); }

/// Distance to go along the E4 circle through J at q, then along the axis from J.
TMA_HD inline real e4_distance_through_join_m(RunwayPoint q, real join_distance_m) {
  return e4_arc_length_m(std::sqrt(q.x_m * q.x_m + q.y_m * q.y_m), std::fabs(fast_atan2(q.y_m, q.x_m))) +
         join_distance_m;
}

/// Part 1: the inbound course offset towards the axis by capture_gain times theta.
TMA_HD inline real capture_heading(RunwayPoint p, const FlowFieldSettings& f) {
  const real theta = fast_atan2(p.y_m, p.x_m);
  real offset = f.capture_gain * std::fabs(theta);
  if (offset > f.capture_max_rad) offset = f.capture_max_rad;
  return wrap_pi(kPi + (theta >= 0.0f ? offset : -offset));
}

/// Heading (runway frame) and distance to go of the intercept field at p.
TMA_HD inline void intercept_field_at(RunwayPoint p, const FlowFieldSettings& f, real& heading, real& distance_m) {
  // A stretched path (path_stretch.hpp) moves J out by extension_m; the cone stays where it
  // is, and between its end and the moved J the final approach course is a corridor.
  const real join_m = f.join_distance_m + f.extension_m;
  // Relative to the join point: the turn circles are centred (0, +R) and (0, -R) there.
  const RunwayPoint q{p.x_m - join_m, p.y_m};
  const real q2 = q.x_m * q.x_m + q.y_m * q.y_m;
  const real two_r_y = 2.0f * f.turn_radius_m * std::fabs(q.y_m);
  const bool beyond_join = q.x_m > 0.0f;
  const real theta = fast_atan2(p.y_m, p.x_m);
  const bool in_cone = p.x_m > 0.0f && p.x_m <= f.join_distance_m && std::fabs(theta) <= f.capture_cone_rad;
  const bool in_corridor = f.extension_m > 0.0f && p.x_m > f.join_distance_m && !beyond_join &&
                           std::fabs(p.y_m) <= f.corridor_halfwidth_m;
  if (in_cone || in_corridor) {  // 1.
    heading = capture_heading(p, f);
    distance_m = e4_arc_length_m(std::sqrt(p.x_m * p.x_m + p.y_m * p.y_m), std::fabs(theta));
    return;
  }
  if (q2 >= two_r_y) {  // 2. outside both turn circles
    tangent_and_turn(q, f, join_m, heading, distance_m);
    return;
  }
  // 3. Inside a turn circle. Beyond J and close to it and the axis, the capture's heading;
  // the distance is along the E4 circle through J all the same, continuous with the final
  // turn's. The capture's own distance, straight to the threshold, is up to the turn's
  // length (pi R) shorter: a progress term that scores the distance to go would pay plans
  // to cut inside the turn.
  const bool tight = beyond_join && q2 < kFinalTurnMinRadius * two_r_y;
  heading = tight ? capture_heading(p, f) : e4_heading_through_join(q);
  distance_m = e4_distance_through_join_m(q, join_m);
}

} // namespace tma
