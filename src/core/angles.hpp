#pragma once
/// @file angles.hpp
/// @brief Angle helpers (SPEC C2: differences wrapped to [-pi, pi]).
#include <cmath>

#include "constants.hpp"
#include "hd.hpp"

namespace tma {

/// Wraps an angle in radians to [-pi, pi].
TMA_HD inline real wrap_pi(real a) {
  // Differences of wrapped angles are within one turn: one add is enough and far cheaper
  // than fmod in the rollout loop; anything else (or NaN) takes the general path.
  if (a >= -kPi && a <= kPi) return a;
  if (a > kPi && a <= 3.0f * kPi) return a - kTwoPi;
  if (a < -kPi && a >= -3.0f * kPi) return a + kTwoPi;
  a = std::fmod(a + kPi, kTwoPi);
  if (a < 0.0f) a += kTwoPi;
  return a - kPi;
}

/// Compass heading psi (deg clockwise from north) to model heading chi (rad CCW from east).
inline real compass_deg_to_chi(real psi_deg) { return wrap_pi((90.0f - psi_deg) * kDegToRad); }

/// Model heading chi (rad CCW from east) to compass heading psi in [0, 360) degrees.
inline real chi_to_compass_deg(real chi) {
  real psi = 90.0f - chi * kRadToDeg;
  psi = std::fmod(psi, 360.0f);
  return psi < 0.0f ? psi + 360.0f : psi;
}

} // namespace tma
