#pragma once
/// @file departure_altitude.hpp
/// @brief J^D_3 per step: distance to the target altitude (report term B), normalised by
/// the range of heights reachable from the current height within j steps at gamma_max and
/// v_max (SPEC E8, report text for B). 1 when as close as any plan could be, 0 when as far.
#include <cmath>

#include "../hd.hpp"

namespace tma {

/// Score of height z_m at predicted step j (1-based) of a horizon starting at height z0_m.
/// @param climb_reach_m  largest height gain per step, dt v_max sin(gamma_max)
/// @param descent_reach_m largest height loss per step, dt v_max sin(-gamma_min)
TMA_HD inline real departure_altitude_score(real z_m, real z0_m, real target_m, int j,
                                            real climb_reach_m, real descent_reach_m) {
  const real hi = z0_m + static_cast<real>(j) * climb_reach_m;
  const real lo = z0_m - static_cast<real>(j) * descent_reach_m;
  const real sup = std::fmax(std::fabs(target_m - lo), std::fabs(target_m - hi));
  const real inf = target_m > hi ? target_m - hi : (target_m < lo ? lo - target_m : 0.0f);
  if (sup - inf < 1e-3f) return 1.0f;  // no plan can change the distance
  return (sup - std::fabs(target_m - z_m)) / (sup - inf);
}

} // namespace tma
