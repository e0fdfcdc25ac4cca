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
  real entry_tas_mps = 128.6f;   ///< before the level segment: the speed it flies now
  real decel_m = 0.0f;           ///< L: level distance to slow at idle to the gate speed
  real glide_tan = 0.0524f;      ///< tan(beta_f)
};

} // namespace tma
