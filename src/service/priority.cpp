#include "priority.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tma::service {

namespace {

/// Distance to the nearest other aircraft (3-D, capped), by a sweep over x: O(n k).
std::vector<double> nearest_neighbour_m(const std::vector<AircraftState>& s) {
  std::vector<std::size_t> by_x(s.size());
  std::iota(by_x.begin(), by_x.end(), std::size_t{0});
  std::sort(by_x.begin(), by_x.end(), [&](std::size_t a, std::size_t b) { return s[a].x_m < s[b].x_m; });
  std::vector<double> nearest(s.size(), kNeighbourCap_m);
  for (std::size_t i = 0; i < by_x.size(); ++i) {
    const AircraftState& a = s[by_x[i]];
    for (std::size_t j = i + 1; j < by_x.size(); ++j) {
      const AircraftState& b = s[by_x[j]];
      const double dx = static_cast<double>(b.x_m) - a.x_m;
      if (dx >= kNeighbourCap_m) break;
      const double d = std::sqrt(dx * dx + std::pow(static_cast<double>(b.y_m) - a.y_m, 2) +
                                 std::pow(static_cast<double>(b.z_m) - a.z_m, 2));
      nearest[by_x[i]] = std::min(nearest[by_x[i]], d);
      nearest[by_x[j]] = std::min(nearest[by_x[j]], d);
    }
  }
  return nearest;
}

}  // namespace

std::vector<std::size_t> choose_for_optimiser(const std::vector<AircraftState>& states, std::size_t capacity,
                                              double runway_x_m, double runway_y_m) {
  std::vector<std::size_t> order(states.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (states.size() <= capacity) return order;
  const std::vector<double> nearest = nearest_neighbour_m(states);
  std::vector<double> score(states.size());
  for (std::size_t i = 0; i < states.size(); ++i) {
    score[i] = std::hypot(states[i].x_m - runway_x_m, states[i].y_m - runway_y_m) + nearest[i];
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return score[a] < score[b]; });
  order.resize(capacity);
  std::sort(order.begin(), order.end());
  return order;
}

}  // namespace tma::service
