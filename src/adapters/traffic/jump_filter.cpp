#include "jump_filter.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "utc_time.hpp"

namespace tma::traffic {
namespace {

enum class Step { Feasible, HorizontalJump, VerticalJump };

Step check_step(const TrackPoint& a, const TrackPoint& b, const CleaningSettings& s) {
  const double dt = std::fabs(b.time_s - a.time_s);
  const double moved_m = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) - 2 * s.position_noise_m;
  if (moved_m > s.max_ground_speed_mps * dt) return Step::HorizontalJump;
  if (is_known(a.z_m) && is_known(b.z_m)) {
    const double climbed_m = std::fabs(b.z_m - a.z_m) - 2 * s.altitude_noise_m;
    if (climbed_m > s.max_vertical_rate_mps * dt) return Step::VerticalJump;
  }
  return Step::Feasible;
}

std::string describe(const Track& t, const TrackPoint& p) {
  return "flight " + t.flight_id + " at " + format_iso8601_utc(p.time_s);
}

// Static limits, independent of the neighbours. An impossible value says the source got that
// value wrong, not the position: the value becomes unknown (and is filled or derived later),
// the point stays for the jump test to judge.
void clear_out_of_range(const Track& t, TrackPoint& p, const CleaningSettings& s, RejectionLog& log) {
  if (is_known(p.altitude_msl_m) &&
      (p.altitude_msl_m < s.min_altitude_msl_m || p.altitude_msl_m > s.max_altitude_msl_m)) {
    log.add(Reject::AltitudeOutOfRange, describe(t, p) + ": " + std::to_string(p.altitude_msl_m) + " m");
    p.altitude_msl_m = kUnknown;
    p.z_m = kUnknown;
  }
  if (is_known(p.ground_speed_mps) && (p.ground_speed_mps < 0 || p.ground_speed_mps > s.max_ground_speed_mps)) {
    log.add(Reject::GroundSpeedOutOfRange, describe(t, p) + ": " + std::to_string(p.ground_speed_mps) + " m/s");
    p.ground_speed_mps = kUnknown;
  }
}

// Marks the points of the longest plausible chain (dynamic programming over the last
// `window` predecessors of each point: O(n window)).
std::vector<bool> longest_plausible_chain(const std::vector<TrackPoint>& pts, const CleaningSettings& s) {
  const std::size_t n = pts.size();
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::vector<std::size_t> length(n, 1), prev(n, kNone);
  const std::size_t window = std::max<std::size_t>(s.link_window, 1);
  for (std::size_t i = 1; i < n; ++i) {
    // Nearest predecessor first, and only a strictly longer chain replaces it: of equal
    // chains, the one with the shorter, better checked link wins.
    for (std::size_t j = i; j-- > 0 && i - j <= window;) {
      if (length[j] + 1 > length[i] && check_step(pts[j], pts[i], s) == Step::Feasible) {
        length[i] = length[j] + 1;
        prev[i] = j;
      }
    }
  }
  std::vector<bool> keep(n, false);
  std::size_t end = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (length[i] > length[end]) end = i;
  }
  for (std::size_t i = end; n > 0 && i != kNone; i = prev[i]) keep[i] = true;
  return keep;
}

} // namespace

void reject_implausible_points(Track& track, const CleaningSettings& s, RejectionLog& log) {
  std::vector<TrackPoint> pts = track.points;
  for (TrackPoint& p : pts) clear_out_of_range(track, p, s, log);
  const std::vector<bool> keep = longest_plausible_chain(pts, s);

  std::vector<TrackPoint> kept;
  kept.reserve(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (keep[i]) {
      kept.push_back(pts[i]);
      continue;
    }
    // The reason is the limit broken from the nearest kept point, before it or else after.
    std::size_t ref = i;
    while (ref > 0 && !keep[ref]) --ref;
    if (!keep[ref]) {
      while (ref + 1 < pts.size() && !keep[ref]) ++ref;
    }
    const Step step = check_step(pts[ref], pts[i], s);
    log.add(step == Step::VerticalJump ? Reject::VerticalJump : Reject::HorizontalJump, describe(track, pts[i]));
  }
  track.points = std::move(kept);
}

} // namespace tma::traffic
