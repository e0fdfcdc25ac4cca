#pragma once
/// @file separation.hpp
/// @brief Binary cylinder separation (report eq. avoidance, SPEC C7).
#include <cmath>

#include "aircraft_state.hpp"
#include "hd.hpp"
#include "model_settings.hpp"

namespace tma {

/// True when two aircraft are separated: horizontally at least the horizontal minimum
/// apart, or vertically at least the vertical minimum apart.
TMA_HD inline bool separated(const SeparationMinima& m, const AircraftState& a,
                             const AircraftState& b) {
  const real dx = a.x_m - b.x_m;
  const real dy = a.y_m - b.y_m;
  // Both tests, joined by a bitwise or: the GPU's inner separation loop then compiles to
  // predicates, not branches (the result is the same as with ||).
  const bool horizontally = dx * dx + dy * dy >= m.horizontal_m * m.horizontal_m;
  const bool vertically = std::fabs(a.z_m - b.z_m) >= m.vertical_m;
  return horizontally | vertically;
}

/// How deep a loss of separation is, in kSeparationLevels steps: the larger of the horizontal
/// and the vertical distance as shares of their minima, times kSeparationLevels, rounded
/// down, of a pair that is not separated (0: at the same point, or a NaN position;
/// kSeparationLevels - 1: just inside). What ranks plans when none avoids a loss
/// (rollout.hpp survival_steps): the one that keeps the aircraft furthest apart.
constexpr int kSeparationLevels = 64;

TMA_HD inline int separation_level(const SeparationMinima& m, const AircraftState& a, const AircraftState& b) {
  const real dx = a.x_m - b.x_m;
  const real dy = a.y_m - b.y_m;
  const real share = std::fmax(std::sqrt(dx * dx + dy * dy) / m.horizontal_m, std::fabs(a.z_m - b.z_m) / m.vertical_m);
  const real level = std::floor(static_cast<real>(kSeparationLevels) * share);
  if (!(level >= 0.0f)) return 0;
  return level > static_cast<real>(kSeparationLevels - 1) ? kSeparationLevels - 1 : static_cast<int>(level);
}

/// The minima the optimiser plans with: the horizontal minimum plus the planning buffer.
TMA_HD inline SeparationMinima planning_minima(const SeparationMinima& m) {
  SeparationMinima p = m;
  p.horizontal_m += m.planning_buffer_m;
  p.planning_buffer_m = 0.0f;
  return p;
}

/// Horizontal distance (m).
TMA_HD inline real horizontal_distance_m(const AircraftState& a, const AircraftState& b) {
  const real dx = a.x_m - b.x_m;
  const real dy = a.y_m - b.y_m;
  return std::sqrt(dx * dx + dy * dy);
}

} // namespace tma
