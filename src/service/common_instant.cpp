#include "common_instant.hpp"

#include <algorithm>

namespace tma::service {

std::size_t bring_to_common_instant(std::vector<Track>& tracks, double max_gap_s, const FlyOn& fly) {
  if (tracks.empty()) return 0;
  const double instant_s =
      std::max_element(tracks.begin(), tracks.end(), [](const Track& a, const Track& b) { return a.time_s < b.time_s; })
          ->time_s;
  std::size_t moved = 0;
  for (Track& t : tracks) {
    const double gap_s = std::min(instant_s - t.time_s, max_gap_s);
    if (!(gap_s > 0.0)) continue;
    t.state = fly(t, gap_s);
    t.time_s += gap_s;
    ++moved;
  }
  return moved;
}

}  // namespace tma::service
