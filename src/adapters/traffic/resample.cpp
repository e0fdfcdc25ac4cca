#include "resample.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "track_interpolation.hpp"

namespace tma::traffic {

Track resample(const Track& track, const ResampleSettings& s) {
  if (!(s.interval_s > 0)) {
    throw std::invalid_argument("resample: interval_s is " + std::to_string(s.interval_s) + ", must be > 0");
  }
  Track out = track;
  out.points.clear();
  const std::vector<TrackPoint>& pts = track.points;
  if (pts.empty()) return out;
  // Integer tick numbers, so the ticks are exact multiples and equal across flights.
  const auto first_tick = static_cast<long long>(std::ceil(pts.front().time_s / s.interval_s));
  if (pts.size() == 1) {
    if (static_cast<double>(first_tick) * s.interval_s == pts.front().time_s) out.points.push_back(pts.front());
    return out;
  }
  std::size_t seg = 0;  // pts[seg].time_s <= t <= pts[seg + 1].time_s
  for (long long tick = first_tick;; ++tick) {
    const double t = static_cast<double>(tick) * s.interval_s;
    if (t > pts.back().time_s) break;
    if (t < pts.front().time_s) continue;  // ceil rounding a hair below the start
    while (pts[seg + 1].time_s < t) ++seg;  // stops at the last point at the latest
    const TrackPoint& a = pts[seg];
    const TrackPoint& b = pts[seg + 1];
    // A tick on a source point takes it as it is; it needs no interpolation.
    if (t == a.time_s) {
      out.points.push_back(a);
    } else if (t == b.time_s) {
      out.points.push_back(b);
    } else if (b.time_s - a.time_s <= s.max_gap_s) {
      out.points.push_back(interpolate_at(a, b, t));
    }
  }
  return out;
}

} // namespace tma::traffic
