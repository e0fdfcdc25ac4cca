#include "test_tracks.hpp"

#include <cmath>

namespace tma::traffic::test {

geodesy::LocalFrame test_frame() { return geodesy::LocalFrame(37.6189, -122.3754, 4.0); }

TrackPoint point_at(const geodesy::LocalFrame& frame, double t_s, double x_m, double y_m, double z_m) {
  const geodesy::Geodetic g = frame.from_model({x_m, y_m, z_m});
  TrackPoint p;
  p.time_s = t_s;
  p.lat_deg = g.lat_deg;
  p.lon_deg = g.lon_deg;
  p.altitude_msl_m = g.height_m;
  return p;
}

Track straight_track(const geodesy::LocalFrame& frame, double x0_m, double y0_m, double z_m, double chi_rad,
                     double speed_mps, double dt_s, int points) {
  Track t;
  t.flight_id = "test";
  for (int i = 0; i < points; ++i) {
    const double d = speed_mps * dt_s * i;
    t.points.push_back(point_at(frame, 1.6e9 + dt_s * i, x0_m + d * std::cos(chi_rad), y0_m + d * std::sin(chi_rad), z_m));
  }
  return t;
}

} // namespace tma::traffic::test
