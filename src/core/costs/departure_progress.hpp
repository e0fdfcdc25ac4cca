#pragma once
/// @file departure_progress.hpp
/// @brief Departures' progress term (a cost-to-go, not in the report): how much nearer its
/// exit point a plan flew over the horizon. The exit point is where the desired bearing
/// meets the TMA boundary, the point the report's bearing term aims a departure at.
///
/// Why: the report's departure terms score where the aircraft is (its bearing from the
/// airport, height, speed) and nothing of where it is going. Over a horizon shorter than
/// the time it takes to reverse a turn (60 s against 50 s of bank change at 10 deg a step),
/// a departure that turned past its bearing scored as well turning on as turning back, and
/// circled (config/service/test/short_mixed.yaml, seeds 1 and 9: 787 deg of turning and
/// still inside the TMA after 700 s). This term pays for the distance gained towards the
/// exit, so the way out always scores better than the way round.
#include <cmath>

#include "../hd.hpp"

namespace tma {

/// Straight-line distance from (x_m, y_m) to the exit point: the TMA boundary of radius
/// `tma_radius_m` round the ARP at `desired_bearing_rad` (CCW from east, like the model's
/// positions). Negative once the aircraft is on or beyond the boundary: it has left.
TMA_HD inline real exit_distance_m(real x_m, real y_m, real desired_bearing_rad, real tma_radius_m) {
  if (x_m * x_m + y_m * y_m >= tma_radius_m * tma_radius_m) return -1.0f;
  const real dx = tma_radius_m * std::cos(desired_bearing_rad) - x_m;
  const real dy = tma_radius_m * std::sin(desired_bearing_rad) - y_m;
  return std::sqrt(dx * dx + dy * dy);
}

/// The progress term in [0, 1]: the distance gained towards the exit point over the horizon
/// as a share of what flying straight at it at `reference_tas_mps` gains. A plan that left
/// the TMA inside the horizon (`end_distance_m` < 0) scores 1; one that flew away scores 0.
TMA_HD inline real exit_progress_score(real start_distance_m, real end_distance_m, real reference_tas_mps,
                                       real horizon_s) {
  if (end_distance_m < 0.0f) return 1.0f;
  const real j = (start_distance_m - end_distance_m) / (reference_tas_mps * horizon_s);
  return j < 0.0f ? 0.0f : (j > 1.0f ? 1.0f : j);
}

} // namespace tma
