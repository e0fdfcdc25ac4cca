#pragma once
/// @file approach_speed.hpp
/// @brief J^A_4 per step (an extension of the report's arrival cost): airspeed against a
/// nominal approach-speed profile along the flow arc, falling linearly from the entry speed
/// to just under the landing-envelope speed P_vs at the envelope's radius. The report's
/// arrival terms reward the 3-degree path but nothing rewards slowing down, so with a 60 s
/// horizon an arrival meets the landing envelope too fast to enter it (it needs about 12 km
/// of level flight at idle to lose 40 m/s) and circles; the profile is the speed analogue of
/// the report's nominal descent trajectory.
#include <cmath>

#include "../flow_field.hpp"
#include "../hd.hpp"
#include "../model_settings.hpp"

namespace tma {

/// Nominal TAS at distance-to-go s along the flow arc.
TMA_HD inline real approach_speed_nominal_mps(const ApproachSpeedProfile& p, real gate_radius_m, real s_m) {
  const real f = (s_m - gate_radius_m) / p.ramp_m;
  const real t = f < 0.0f ? 0.0f : (f > 1.0f ? 1.0f : f);
  return p.gate_tas_mps + t * (p.entry_tas_mps - p.gate_tas_mps);
}

/// @param s_m distance to go along the flow field (FlowSample::distance_m)
TMA_HD inline real approach_speed_score(const ApproachSpeedProfile& p, real gate_radius_m, real s_m, real tas_mps,
                                        real scale_mps) {
  const real s = s_m;
  const real j = 1.0f - std::fabs(tas_mps - approach_speed_nominal_mps(p, gate_radius_m, s)) / scale_mps;
  return j < 0.0f ? 0.0f : j;  // beyond the scale every speed is equally bad
}

} // namespace tma
