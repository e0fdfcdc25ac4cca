#include "conflict_pairs.hpp"

#include <cmath>

namespace tma::display {

namespace {

/// The first instant both tracks predict at which the pair is inside both minima.
bool first_loss(const DisplayAircraft& a, const DisplayAircraft& b, const SeparationMinima& m, ConflictPair& out) {
  for (const PredictedPoint& p : a.predicted) {
    for (const PredictedPoint& q : b.predicted) {
      if (std::fabs(p.time_s - q.time_s) > kSameInstantS) continue;
      const double lateral_m = std::hypot(p.x_m - q.x_m, p.y_m - q.y_m);
      const double vertical_m = std::fabs(p.z_m - q.z_m);
      if (lateral_m < m.horizontal_m && vertical_m < m.vertical_m) {
        out = {a.id, b.id, p.time_s, lateral_m, vertical_m};
        return true;
      }
    }
  }
  return false;
}

}  // namespace

std::vector<ConflictPair> find_conflicts(const std::vector<DisplayAircraft>& aircraft, const SeparationMinima& minima) {
  std::vector<ConflictPair> pairs;
  for (std::size_t i = 0; i < aircraft.size(); ++i) {
    for (std::size_t j = i + 1; j < aircraft.size(); ++j) {
      ConflictPair c;
      if (first_loss(aircraft[i], aircraft[j], minima, c)) pairs.push_back(c);
    }
  }
  return pairs;
}

std::vector<PredictedPoint> dead_reckon(const AircraftState& s, double vertical_rate_mps, double time_s, double step_s,
                                        int steps) {
  std::vector<PredictedPoint> points;
  points.reserve(static_cast<std::size_t>(steps));
  const double vx_mps = s.tas_mps * std::cos(s.chi_rad);  // chi: CCW from east (SPEC C2)
  const double vy_mps = s.tas_mps * std::sin(s.chi_rad);
  for (int k = 1; k <= steps; ++k) {
    const double dt_s = k * step_s;
    points.push_back({time_s + dt_s, s.x_m + vx_mps * dt_s, s.y_m + vy_mps * dt_s, s.z_m + vertical_rate_mps * dt_s});
  }
  return points;
}

} // namespace tma::display
