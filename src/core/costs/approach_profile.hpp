#pragma once
/// @file approach_profile.hpp
/// @brief The reference approach profile along the distance to go, and the arrival terms
/// that use it (issue 15: "height and speed targets along the distance to go come from the
/// reference profile, not a fixed 3 deg from anywhere"; a cost-to-go).
///
/// The profile, outward from the landing gate (the envelope's radius s_g along the field):
/// inside the gate the glide path, z = tan(beta_f) s; from the gate out to s_g + L a level
/// segment at the gate height z_g, on which the aircraft slows at idle from the entry
/// speed to the gate speed (it meets the glide path from below at the gate, as an ILS
/// approach does); beyond it a continuous descent at idle at the entry speed, from z_g at
/// s_g + L, at the type's own idle descent angle. L is the level
/// distance the aircraft's own drag needs (prepare_tasks, from the performance model): on
/// a 3 deg descent at idle an airliner barely slows (drag to weight is close to sin 3 deg),
/// so a profile that descends all the way reaches the gate too fast, and a 60 s horizon
/// cannot see that coming. Speed: v^2 falls linearly over the level segment (constant
/// deceleration) to the gate speed.
///
/// The cost-to-go: the time the profile takes from a distance to go to the gate, in closed
/// form; the progress term scores how much of it a plan used up over the horizon, so a
/// plan that loops or turns away scores less than one that follows the field.
#include <cmath>

#include "../hd.hpp"
#include "../model_settings.hpp"
#include "../approach_profile_params.hpp"

namespace tma {

TMA_HD inline real profile_height_m(const ApproachProfile& p, real s_m) {
  if (s_m <= p.gate_m) return p.glide_tan * s_m;
  const real beyond = s_m - p.gate_m - p.decel_m;
  return p.gate_z_m + (beyond > 0.0f ? p.descent_tan * beyond : 0.0f);
}

TMA_HD inline real profile_tas_mps(const ApproachProfile& p, real s_m) {
  if (s_m <= p.gate_m) return p.gate_tas_mps;
  if (s_m >= p.gate_m + p.decel_m) return p.entry_tas_mps;
  const real f = (s_m - p.gate_m) / p.decel_m;  // decel_m > 0 here
  const real g2 = p.gate_tas_mps * p.gate_tas_mps;
  return std::sqrt(g2 + f * (p.entry_tas_mps * p.entry_tas_mps - g2));
}

/// Time along the profile from distance to go s to the gate (0 inside the gate).
TMA_HD inline real profile_time_to_gate_s(const ApproachProfile& p, real s_m) {
  if (s_m <= p.gate_m) return 0.0f;
  const real level = s_m < p.gate_m + p.decel_m ? s_m - p.gate_m : p.decel_m;
  real t = 0.0f;
  // v^2 = v_g^2 + k u over the level segment: the time over u is 2 (v(u) - v_g) / k.
  const real g2 = p.gate_tas_mps * p.gate_tas_mps;
  const real k = p.decel_m > 1.0f ? (p.entry_tas_mps * p.entry_tas_mps - g2) / p.decel_m : 0.0f;
  if (k > 1e-6f) {
    t += 2.0f * (std::sqrt(g2 + k * level) - p.gate_tas_mps) / k;
  } else {
    t += level / p.gate_tas_mps;
  }
  const real beyond = s_m - p.gate_m - p.decel_m;
  if (beyond > 0.0f) t += beyond / p.entry_tas_mps;
  return t;
}

/// Per-step descent term with the profile: the glide angle to the threshold against the
/// profile's at the same distance to go, tan(beta - beta_ref) = (z - z_ref) s / (s^2 + z
/// z_ref), against `scale_rad` (the tangent stands for the angle: within 0.1 % at these
/// angles, and no atan2). An angle, not a height, as the report's term and the landing
/// envelope are: metres matter more close in, where the envelope's 1 deg is 175 m at the
/// gate, than 30 km out. Beyond `error_distance_max_m` (> 0) the angle is seen from that
/// distance instead (ReferenceProfileSettings::error_distance_max_m says why).
TMA_HD inline real profile_height_score(const ApproachProfile& p, real s_m, real z_m, real scale_rad,
                                        real error_distance_max_m) {
  const real s_clamped = s_m > 100.0f ? s_m : 100.0f;
  const real z_ref = profile_height_m(p, s_clamped);
  const real s = error_distance_max_m > 0.0f && s_clamped > error_distance_max_m ? error_distance_max_m : s_clamped;
  const real tan_error = std::fabs(z_m - z_ref) * s / (s * s + std::fmax(z_m, 0.0f) * z_ref);
  const real j = 1.0f - tan_error / scale_rad;
  return j < 0.0f ? 0.0f : j;
}

/// Per-step approach-speed term with the profile.
TMA_HD inline real profile_speed_score(const ApproachProfile& p, real s_m, real tas_mps, real scale_mps) {
  const real j = 1.0f - std::fabs(tas_mps - profile_tas_mps(p, s_m)) / scale_mps;
  return j < 0.0f ? 0.0f : j;
}

/// The progress term (cost-to-go): the profile time a plan used up over the horizon,
/// as a share of the horizon's length, in [0, 1]. A plan that lands inside the horizon
/// scores 1.
/// `end_distance_m` < 0 marks a plan that landed.
TMA_HD inline real progress_score(const ApproachProfile& p, real start_distance_m, real end_distance_m,
                                  real horizon_s) {
  if (end_distance_m < 0.0f) return 1.0f;
  const real used = profile_time_to_gate_s(p, start_distance_m) - profile_time_to_gate_s(p, end_distance_m);
  const real j = used / horizon_s;
  return j < 0.0f ? 0.0f : (j > 1.0f ? 1.0f : j);
}

} // namespace tma
