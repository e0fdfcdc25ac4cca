#include "time_order.hpp"

#include <algorithm>

#include "utc_time.hpp"

namespace tma::traffic {

void sort_and_drop_duplicates(Track& track, RejectionLog& log) {
  std::vector<TrackPoint>& pts = track.points;
  std::stable_sort(pts.begin(), pts.end(), [](const TrackPoint& a, const TrackPoint& b) { return a.time_s < b.time_s; });
  std::vector<TrackPoint> kept;
  kept.reserve(pts.size());
  for (const TrackPoint& p : pts) {
    if (!kept.empty() && p.time_s == kept.back().time_s) {
      log.add(Reject::DuplicateTime, "flight " + track.flight_id + " at " + format_iso8601_utc(p.time_s));
      continue;
    }
    kept.push_back(p);
  }
  pts = std::move(kept);
}

} // namespace tma::traffic
