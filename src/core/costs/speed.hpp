#pragma once
/// @file speed.hpp
/// @brief J^D_4 per step: airspeed against the desired airspeed (report term C), scaled by a
/// stated speed error at which the term reaches 0 (SPEC E8, default 50 m/s).
#include <cmath>

#include "../hd.hpp"

namespace tma {

TMA_HD inline real speed_score(real tas_mps, real target_mps, real scale_mps) {
  const real j = 1.0f - std::fabs(tas_mps - target_mps) / scale_mps;
  return j < 0.0f ? 0.0f : j;  // beyond the scale every speed is equally bad
}

} // namespace tma
