#pragma once
/// @file approach_profile_params.hpp
/// @brief The numbers of one arrival's reference approach profile (costs/approach_profile.hpp),
/// worked out once per update on the host (prepare_tasks).
#include "hd.hpp"

namespace tma {

struct ApproachProfile {
  real gate_m = 10000.0f;        ///< s_g: the landing envelope's radius, along the field
  real gate_z_m = 524.0f;        ///< z_g = tan(beta_f) s_g
  real gate_tas_mps = 85.0f;
  real entry_tas_mps = 128.6f;   ///< before the level segment (ApproachSpeedProfile::entry_tas_mps)
  real decel_m = 0.0f;           ///< L: level distance to slow at idle to the gate speed
  real glide_tan = 0.0524f;      ///< tan(beta_f): inside the gate
  /// Beyond the level segment: the tangent of the type's idle descent angle at the entry
  /// speed, clean (a continuous descent at idle holds its speed on it): 2.1 deg for an
  /// A320 at 250 kt, where 3 deg would make it gain speed it cannot lose before the gate.
  real descent_tan = 0.0524f;
  /// The steepest descent the path stretch plans with (path_stretch.hpp): descent_tan, or,
  /// where an arrival may use the speed brakes (EnvelopeLimits::arrival_speed_brake_max),
  /// the same share of the descent that holds the entry speed at idle with them out: a
  /// height excess they can take off needs no longer path (an A320 at 250 kt: 4.1 deg
  /// fully out against 2.1 clean, of which the profile takes descent_fraction).
  real stretch_descent_tan = 0.0524f;
};

} // namespace tma
