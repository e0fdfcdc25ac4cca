#include "tma_clip.hpp"

#include <algorithm>
#include <cmath>

#include "track_interpolation.hpp"

namespace tma::traffic {
namespace {

bool inside(const TrackPoint& p, double r) { return std::hypot(p.x_m, p.y_m) <= r; }

// Fraction s in [0, 1] where a + s (b - a) is on the circle of radius r, for a segment
// with one end on each side. |a + s d|^2 = r^2 is a quadratic in s; the root wanted is the
// one in [0, 1] (with one end strictly outside and one inside, there is exactly one).
double crossing_fraction(const TrackPoint& a, const TrackPoint& b, double r) {
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  const double qa = dx * dx + dy * dy;
  const double qb = 2 * (a.x_m * dx + a.y_m * dy);
  const double qc = a.x_m * a.x_m + a.y_m * a.y_m - r * r;
  const double disc = std::max(0.0, qb * qb - 4 * qa * qc);
  const double root = std::sqrt(disc);
  // a outside (qc > 0): entering, the smaller root; a inside: leaving, the larger.
  const double s = qc > 0 ? (-qb - root) / (2 * qa) : (-qb + root) / (2 * qa);
  return std::clamp(s, 0.0, 1.0);
}

} // namespace

std::optional<TmaPassage> clip_to_tma(const Track& track, double radius_m) {
  const std::vector<TrackPoint>& pts = track.points;
  const auto first = std::find_if(pts.begin(), pts.end(), [&](const TrackPoint& p) { return inside(p, radius_m); });
  if (first == pts.end()) return std::nullopt;
  const auto last_rev = std::find_if(pts.rbegin(), pts.rend(), [&](const TrackPoint& p) { return inside(p, radius_m); });
  const std::size_t i_in = static_cast<std::size_t>(first - pts.begin());
  const std::size_t i_out = pts.size() - 1 - static_cast<std::size_t>(last_rev - pts.rbegin());

  TmaPassage passage;
  passage.starts_inside = i_in == 0;
  passage.ends_inside = i_out + 1 == pts.size();
  passage.entry = passage.starts_inside
                      ? pts.front()
                      : interpolate(pts[i_in - 1], pts[i_in], crossing_fraction(pts[i_in - 1], pts[i_in], radius_m));
  passage.exit = passage.ends_inside
                     ? pts.back()
                     : interpolate(pts[i_out], pts[i_out + 1], crossing_fraction(pts[i_out], pts[i_out + 1], radius_m));
  passage.entry_time_s = passage.entry.time_s;
  passage.exit_time_s = passage.exit.time_s;

  passage.track = track;
  passage.track.points.clear();
  if (!passage.starts_inside && passage.entry.time_s < pts[i_in].time_s) passage.track.points.push_back(passage.entry);
  passage.track.points.insert(passage.track.points.end(), pts.begin() + static_cast<std::ptrdiff_t>(i_in),
                              pts.begin() + static_cast<std::ptrdiff_t>(i_out) + 1);
  if (!passage.ends_inside && passage.exit.time_s > pts[i_out].time_s) passage.track.points.push_back(passage.exit);
  return passage;
}

} // namespace tma::traffic
