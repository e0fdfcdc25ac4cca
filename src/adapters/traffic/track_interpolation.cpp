#include "track_interpolation.hpp"

#include <cmath>

namespace tma::traffic {
namespace {

constexpr double kPiD = 3.14159265358979323846;

double lerp(double a, double b, double s) { return a + s * (b - a); }

// Along the shorter arc; the result is wrapped to [-pi, pi] (SPEC C2).
double lerp_angle_rad(double a, double b, double s) {
  const double d = std::remainder(b - a, 2 * kPiD);
  return std::remainder(a + s * d, 2 * kPiD);
}

double lerp_angle_deg(double a, double b, double s) {
  const double d = std::remainder(b - a, 360.0);
  const double v = std::fmod(a + s * d, 360.0);
  return v < 0 ? v + 360.0 : v;
}

} // namespace

TrackPoint interpolate(const TrackPoint& a, const TrackPoint& b, double s) {
  TrackPoint p;
  p.time_s = lerp(a.time_s, b.time_s, s);
  p.lat_deg = lerp(a.lat_deg, b.lat_deg, s);
  p.lon_deg = lerp(a.lon_deg, b.lon_deg, s);
  p.altitude_msl_m = lerp(a.altitude_msl_m, b.altitude_msl_m, s);
  p.ground_speed_mps = lerp(a.ground_speed_mps, b.ground_speed_mps, s);
  p.track_true_deg = lerp_angle_deg(a.track_true_deg, b.track_true_deg, s);
  p.vertical_rate_mps = lerp(a.vertical_rate_mps, b.vertical_rate_mps, s);
  p.x_m = lerp(a.x_m, b.x_m, s);
  p.y_m = lerp(a.y_m, b.y_m, s);
  p.z_m = lerp(a.z_m, b.z_m, s);
  p.track_chi_rad = lerp_angle_rad(a.track_chi_rad, b.track_chi_rad, s);
  p.heading_chi_rad = lerp_angle_rad(a.heading_chi_rad, b.heading_chi_rad, s);
  p.tas_mps = lerp(a.tas_mps, b.tas_mps, s);
  p.derived = static_cast<std::uint8_t>(a.derived | b.derived | kInterpolated);
  return p;
}

TrackPoint interpolate_at(const TrackPoint& a, const TrackPoint& b, double time_s) {
  const double s = (time_s - a.time_s) / (b.time_s - a.time_s);
  TrackPoint p = interpolate(a, b, s);
  p.time_s = time_s;  // exact, not a + s (b - a) rounded
  return p;
}

} // namespace tma::traffic
