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

/// Rate at which the desired speed may rise above the 250 kt limit once over its ceiling
/// (m/s per m of height): 50 m/s over 1,000 m, an airliner's acceleration segment after
/// 10,000 ft.
constexpr real kSpeedRampPerMetre = 0.05f;

/// The desired speed where a plan may fly it: a target above the 250 kt limit (a recorded
/// exit at 350 kt) is cut to the limit below its ceiling and rises from it above, with no
/// step at the ceiling. Scored against the target itself, every speed under the limit
/// scored 0 (beyond the scale) and re-flown SFO departures climbed out at their initial
/// 95 m/s, slowly and on more fuel; cut without the ramp, the score fell from 1 to 0 at the
/// ceiling and kept them under it.
TMA_HD inline real reachable_target_tas_mps(real target_mps, bool limited, real limit_mps, real ceiling_m, real z_m) {
  if (!limited) return target_mps;
  const real above = z_m > ceiling_m ? z_m - ceiling_m : 0.0f;
  const real cap = limit_mps + kSpeedRampPerMetre * above;
  return target_mps < cap ? target_mps : cap;
}

} // namespace tma
