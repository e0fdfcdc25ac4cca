#pragma once
/// @file path_stretch.hpp
/// @brief Path stretching: an arrival too high for the guidance's distance to go has its
/// join point moved out along the extended centreline, as a controller extends a downwind
/// leg (issue 16: the recorded SFO arrivals enter above the profile, and with a fixed join
/// point they flew to it and lost the height in loops there).
///
/// An aircraft at height z needs the distance to go from which it can still make its profile
/// (costs/approach_profile.hpp): the level segment and the descent at the type's idle angle,
/// or at the steeper one the speed brakes allow where the envelope lets it use them. Speed above the profile's entry speed counts as height, v^2 / 2g (at idle on the
/// profile's descent it has nowhere else to go). With the join point J moved out by e the
/// intercept field's distance to go grows (about 2 e for an aircraft behind J, which flies
/// out on the downwind side and back); prepare_tasks takes the smallest e, in whole steps,
/// whose path is long enough, at most stretch_max_m, and each update works it out afresh
/// from where the aircraft is, so a stretch shrinks as the height comes off (a controller's
/// "turn base now") and is 0 once the aircraft is on its profile.
///
/// An aircraft already on the final approach course (near the axis, flying within 30 deg of
/// the inbound course) is never sent back out: it is committed to the approach; the descent
/// and the level segment take up what height is left, and the landing envelope decides. So
/// is one beyond the farthest join point near the axis: moving J out along the axis cannot
/// lengthen its path (a controller would vector it off the course; not done here).
#include <cmath>

#include "angles.hpp"
#include "approach_profile_params.hpp"
#include "costs/approach_profile.hpp"
#include "flow_field.hpp"
#include "model_settings.hpp"
#include "runway_frame.hpp"

namespace tma {

/// The distance to go at which the profile is at height z_m (the inverse of
/// profile_height_m; on the level segment, its outer end).
inline real profile_distance_at_height_m(const ApproachProfile& p, real z_m) {
  if (z_m < p.gate_z_m) return z_m / p.glide_tan;
  return p.gate_m + p.decel_m + (z_m - p.gate_z_m) / p.descent_tan;
}

/// The shortest distance to go from which an arrival at height z_m still makes the gate:
/// the profile's, descending at the steepest angle it may plan (stretch_descent_tan: with
/// the speed brakes where allowed) down to the level segment.
inline real shortest_distance_from_height_m(const ApproachProfile& p, real z_m) {
  if (z_m < p.gate_z_m) return z_m / p.glide_tan;
  return p.gate_m + p.decel_m + (z_m - p.gate_z_m) / p.stretch_descent_tan;
}

/// Whether an aircraft at p flying runway-frame heading chi is established on the final
/// approach course: within twice the corridor's half-width of the axis (the margin keeps
/// one that weaves at the corridor's edge from being sent out and back in turn), in front
/// of the threshold, and heading within 30 deg of inbound. The cone inside the nominal join
/// point needs no test: the field there does not depend on the extension.
inline bool on_final_approach_course(RunwayPoint p, real chi_runway_rad, const FlowFieldSettings& f) {
  return p.x_m > 0.0f && std::fabs(p.y_m) <= 2.0f * f.corridor_halfwidth_m &&
         std::fabs(wrap_pi(chi_runway_rad - kPi)) <= kPi / 6.0f;
}

/// The farthest join point from the threshold along the extended centreline whose final
/// turn (radius R either side of the axis) stays inside a TMA of radius tma_radius_m round
/// the local origin (the ARP): |threshold + X u| = tma_radius - 2 R, u the axis direction.
inline real join_limit_m(const RunwayFrame& f, real tma_radius_m, real turn_radius_m) {
  const real r = tma_radius_m - 2.0f * turn_radius_m;
  const real b = f.threshold_x_m * f.cos_axis + f.threshold_y_m * f.sin_axis;
  const real c = f.threshold_x_m * f.threshold_x_m + f.threshold_y_m * f.threshold_y_m - r * r;
  const real disc = b * b - c;
  return r > 0.0f && disc > 0.0f ? -b + std::sqrt(disc) : 0.0f;
}

/// How far to move the join point out for an aircraft at p (runway frame), heading chi
/// (runway frame), at height z and true airspeed v, flying `profile`; `limit_m` bounds the
/// moved join point's distance from the threshold (the TMA). 0 where stretching is off,
/// not needed or not possible. `sequence_distance_m`: the distance to go the landing
/// sequence asks for (landing_sequence.hpp: a delay to absorb), 0 for none; the path is
/// stretched to the longer of it and the height's need.
inline real join_extension_m(RunwayPoint p, real chi_runway_rad, real z_m, real tas_mps, const ApproachProfile& profile,
                             const FlowFieldSettings& f, real limit_m, real sequence_distance_m = 0.0f) {
  if (f.kind != FlowKind::Intercept || f.stretch_max_m <= 0.0f) return 0.0f;
  if (on_final_approach_course(p, chi_runway_rad, f)) return 0.0f;
  const real excess_v2 = tas_mps * tas_mps - profile.entry_tas_mps * profile.entry_tas_mps;
  const real energy_z_m = z_m + (excess_v2 > 0.0f ? excess_v2 / (2.0f * 9.80665f) : 0.0f);
  const real needed_m =
      std::fmax(shortest_distance_from_height_m(profile, energy_z_m - f.stretch_tolerance_m), sequence_distance_m);
  // From the nominal join point, whatever extension `f` carries now (the reference flight
  // passes its own back in: measured against that, the longest path gained nothing over
  // itself and the stretch flipped between it and 0 every other time).
  FlowFieldSettings moved = f;
  moved.extension_m = 0.0f;
  const real nominal_m = flow_sample(p, moved).distance_m;
  if (nominal_m >= needed_m) return 0.0f;
  const real most_m = std::fmin(f.stretch_max_m, limit_m - f.join_distance_m);
  real best_m = 0.0f;
  real best_distance_m = 0.0f;
  for (real e = f.stretch_step_m; e <= most_m + 1.0f; e += f.stretch_step_m) {
    moved.extension_m = e;
    const real d = flow_sample(p, moved).distance_m;
    if (d >= needed_m) return e;
    if (d > best_distance_m) {
      best_distance_m = d;
      best_m = e;
    }
  }
  // Not long enough anywhere inside the limit: the longest there is, where it is longer at
  // all (an aircraft beyond the farthest join point, near the axis, gains nothing).
  return best_distance_m > nominal_m + f.stretch_step_m ? best_m : 0.0f;
}

}  // namespace tma
