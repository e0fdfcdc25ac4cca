#include "common_instant.hpp"

#include <algorithm>
#include <cmath>

namespace tma::service {

std::size_t bring_to_common_instant(std::vector<Track>& tracks, double max_gap_s) {
  if (tracks.empty()) return 0;
  const double instant_s =
      std::max_element(tracks.begin(), tracks.end(), [](const Track& a, const Track& b) { return a.time_s < b.time_s; })
          ->time_s;
  std::size_t moved = 0;
  for (Track& t : tracks) {
    const double gap_s = std::min(instant_s - t.time_s, max_gap_s);
    if (!(gap_s > 0.0)) continue;
    // SPEC C1/C2: x east, y north, heading counter-clockwise from east.
    const double run_m = static_cast<double>(t.state.tas_mps) * gap_s;
    t.state.x_m = static_cast<real>(t.state.x_m + run_m * std::cos(static_cast<double>(t.state.chi_rad)));
    t.state.y_m = static_cast<real>(t.state.y_m + run_m * std::sin(static_cast<double>(t.state.chi_rad)));
    t.time_s += gap_s;
    ++moved;
  }
  return moved;
}

}  // namespace tma::service
