#include "runway_use.hpp"

#include <cmath>
#include <limits>

#include "core/angles.hpp"
#include "core/runway_frame.hpp"

namespace tma::refly {

std::string runway_end_of(const Airport& airport, const traffic::TrackPoint& p, bool arrival,
                          const RunwayMatchSettings& s) {
  if (!traffic::is_known(p.x_m) || !traffic::is_known(p.y_m)) return {};
  const double course = traffic::is_known(p.track_chi_rad) ? p.track_chi_rad : p.heading_chi_rad;
  if (!traffic::is_known(course)) return {};
  std::string best;
  double best_cross = std::numeric_limits<double>::infinity();
  for (const Runway& r : airport.runways) {
    const RunwayFrame f = r.frame();
    const RunwayPoint q = to_runway_frame(f, static_cast<real>(p.x_m), static_cast<real>(p.y_m));
    // In the runway frame (SPEC C5) an aircraft flying the landing direction has heading pi,
    // on final at x > 0, after take-off from this end at x < 0.
    const double heading_error = std::fabs(wrap_pi(to_runway_heading(f, static_cast<real>(course)) - kPi));
    if (heading_error * kRadToDeg > s.max_heading_error_deg) continue;
    if (arrival ? q.x_m < -500.0f : q.x_m > 500.0f) continue;
    if (std::hypot(q.x_m, q.y_m) > s.max_distance_m) continue;
    const double cross = std::fabs(q.y_m);
    if (cross <= s.max_cross_track_m && cross < best_cross) {
      best_cross = cross;
      best = r.name;
    }
  }
  return best;
}

RunwayUse count_runway_use(const Airport& airport, const std::vector<const traffic::TmaPassage*>& passages,
                           const RunwayMatchSettings& settings) {
  RunwayUse u;
  for (const traffic::TmaPassage* p : passages) {
    if (p->track.points.empty()) continue;
    if (p->track.role == traffic::TrackRole::Arrival && p->ends_inside) {
      const std::string end = runway_end_of(airport, p->track.points.back(), true, settings);
      if (end.empty()) ++u.arrivals_unmatched; else ++u.arrivals[end];
    } else if (p->track.role == traffic::TrackRole::Departure && p->starts_inside) {
      const std::string end = runway_end_of(airport, p->track.points.front(), false, settings);
      if (end.empty()) ++u.departures_unmatched; else ++u.departures[end];
    }
  }
  return u;
}

std::string choose_runway(const std::string& requested, const std::map<std::string, int>& counts,
                          const std::string& fallback, std::string& why) {
  if (!requested.empty()) {
    why = "as asked";
    return requested;
  }
  std::string best;
  int best_n = 0;
  for (const auto& [end, n] : counts) {
    if (n > best_n) {
      best = end;
      best_n = n;
    }
  }
  if (best.empty()) {
    why = "the airport file's (no flight of the window matched a runway end)";
    return fallback;
  }
  int total = 0;
  for (const auto& [end, n] : counts) total += n;
  why = "the data's: " + std::to_string(best_n) + " of " + std::to_string(total) + " matched flights";
  return best;
}

} // namespace tma::refly
