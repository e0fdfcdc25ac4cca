#pragma once
/// @file departure_bearing.hpp
/// @brief J^D_1 per step: bearing of the aircraft from the airport against its desired
/// bearing (report term A; SPEC E8: 1 - |angle error| / pi, so 1 on the desired bearing and
/// 0.5 at 90 degrees).
#include <cmath>

#include "../angles.hpp"
#include "../hd.hpp"

namespace tma {

/// @param desired_bearing_rad desired bearing from the ARP, model convention (CCW from east)
TMA_HD inline real departure_bearing_score(real x_m, real y_m, real desired_bearing_rad) {
  const real bearing = fast_atan2(y_m, x_m);
  return 1.0f - std::fabs(wrap_pi(bearing - desired_bearing_rad)) / kPi;
}

} // namespace tma
