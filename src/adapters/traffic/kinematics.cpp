#include "kinematics.hpp"

#include <cmath>
#include <vector>

#include "utc_time.hpp"

namespace tma::traffic {
namespace {

// A displacement shorter than this over a difference is treated as no movement: the course
// of sub-metre moves is set by position rounding, not by the aircraft.
constexpr double kMinCourseDisplacementM = 1.0;

} // namespace

void fill_altitude_gaps(Track& track, double field_elevation_m, RejectionLog& log) {
  std::vector<TrackPoint>& pts = track.points;
  std::size_t prev = pts.size();  // index of the last measured altitude, none yet
  std::vector<bool> drop(pts.size(), false);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!is_known(pts[i].altitude_msl_m)) continue;
    if (prev == pts.size()) {
      for (std::size_t j = 0; j < i; ++j) drop[j] = true;
    } else {
      const TrackPoint& a = pts[prev];
      const TrackPoint& b = pts[i];
      for (std::size_t j = prev + 1; j < i; ++j) {
        const double s = (pts[j].time_s - a.time_s) / (b.time_s - a.time_s);
        pts[j].altitude_msl_m = a.altitude_msl_m + s * (b.altitude_msl_m - a.altitude_msl_m);
        pts[j].z_m = pts[j].altitude_msl_m - field_elevation_m;
        pts[j].derived |= kDerivedAltitude;
      }
    }
    prev = i;
  }
  for (std::size_t j = (prev == pts.size() ? 0 : prev + 1); j < pts.size(); ++j) drop[j] = true;

  std::vector<TrackPoint> kept;
  kept.reserve(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (drop[i]) {
      log.add(Reject::UnfilledAltitude, "flight " + track.flight_id + " at " + format_iso8601_utc(pts[i].time_s) +
                                            ": no measured altitude on both sides");
    } else {
      kept.push_back(pts[i]);
    }
  }
  pts = std::move(kept);
}

void derive_missing_kinematics(Track& track) {
  std::vector<TrackPoint>& pts = track.points;
  const std::size_t n = pts.size();
  if (n < 2) return;
  for (std::size_t i = 0; i < n; ++i) {
    const TrackPoint& a = pts[i == 0 ? 0 : i - 1];
    const TrackPoint& b = pts[i + 1 == n ? n - 1 : i + 1];
    TrackPoint& p = pts[i];
    const double dt = b.time_s - a.time_s;
    const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
    const double dist = std::hypot(dx, dy);
    if (!is_known(p.track_chi_rad)) {
      if (dist >= kMinCourseDisplacementM) {
        p.track_chi_rad = std::atan2(dy, dx);
      } else if (i > 0) {
        p.track_chi_rad = pts[i - 1].track_chi_rad;
      }
      p.derived |= kDerivedTrack;
    }
    if (!is_known(p.ground_speed_mps)) {
      p.ground_speed_mps = dist / dt;
      p.derived |= kDerivedGroundSpeed;
    }
    if (!is_known(p.vertical_rate_mps) && is_known(a.z_m) && is_known(b.z_m)) {
      p.vertical_rate_mps = (b.z_m - a.z_m) / dt;
      p.derived |= kDerivedVerticalRate;
    }
  }
  // A stationary start has no course before it to copy: take the first one found.
  std::size_t first = 0;
  while (first < n && !is_known(pts[first].track_chi_rad)) ++first;
  for (std::size_t i = 0; i < first && first < n; ++i) pts[i].track_chi_rad = pts[first].track_chi_rad;
}

void compute_air_data(Track& track, double wind_u_mps, double wind_v_mps) {
  for (TrackPoint& p : track.points) {
    if (!is_known(p.track_chi_rad) || !is_known(p.ground_speed_mps)) continue;
    const double air_x = p.ground_speed_mps * std::cos(p.track_chi_rad) - wind_u_mps;
    const double air_y = p.ground_speed_mps * std::sin(p.track_chi_rad) - wind_v_mps;
    const double horizontal = std::hypot(air_x, air_y);
    // With no airspeed the heading is undefined; keep the course rather than atan2(0, 0).
    p.heading_chi_rad = horizontal > 0 ? std::atan2(air_y, air_x) : p.track_chi_rad;
    const double vertical = is_known(p.vertical_rate_mps) ? p.vertical_rate_mps : 0.0;
    p.tas_mps = std::hypot(horizontal, vertical);
  }
}

} // namespace tma::traffic
