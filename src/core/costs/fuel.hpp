#pragma once
/// @file fuel.hpp
/// @brief J^D_2 and J^A_3: fuel over the horizon, J = 1 - burn / F_max with
/// F_max = H dt FF(T_max) at the current state (SPEC E3, which fixes the report's sign).
#include "../constants.hpp"
#include "../hd.hpp"

namespace tma {

/// @param burn_kg  m(k) - m(k+H) over the predicted horizon
/// @param f_max_kg fuel at maximum thrust over the horizon, from the current state
TMA_HD inline real fuel_score(real burn_kg, real f_max_kg) {
  const real j = 1.0f - burn_kg / f_max_kg;
  // T_max is taken at the current state; lower in the horizon it grows a little, so a
  // full-throttle descent can burn slightly more than F_max: the bound is the term's floor.
  return j < 0.0f ? 0.0f : (j > 1.0f ? 1.0f : j);
}

} // namespace tma
