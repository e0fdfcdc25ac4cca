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

/// atan2 for the rollout loop: the same instructions on the CPU and the GPU (libm's and
/// CUDA's differ, and both are far slower). The quotient of the smaller by the larger
/// magnitude is reduced to |u| <= tan(pi/8), in one division, and atan(u) taken from Cephes'
/// single-precision polynomial (S. Moshier, atanf.c); the octant then sets the angle. Within
/// 3e-7 rad of std::atan2 (tests/core, Angles); atan2(0, 0) = 0; NaN in, NaN out.
TMA_HD inline real fast_atan2(real y, real x) {
  if (x != x || y != y) return x + y;  // NaN (a diverged state) stays NaN
  const real ax = std::fabs(x), ay = std::fabs(y);
  const real big = ax > ay ? ax : ay;
  const real small = ax > ay ? ay : ax;
  // u = t or (t - 1) / (t + 1) for t = small / big, written as one quotient (one division).
  constexpr real kTanPiOver8 = 0.414213562373095f;
  const bool upper = small > kTanPiOver8 * big;
  const real num = upper ? small - big : small;
  const real den = upper ? small + big : big;
  const real u = den > 0.0f ? num / den : 0.0f;  // in [-tan(pi/8), tan(pi/8)]
  const real z = u * u;
  real a = (((8.05374449538e-2f * z - 1.38776856032e-1f) * z + 1.99777106478e-1f) * z - 3.33329491539e-1f) * z * u + u;
  if (upper) a += 0.25f * kPi;
  if (ay > ax) a = 0.5f * kPi - a;
  if (x < 0.0f) a = kPi - a;
  return y < 0.0f ? -a : a;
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
