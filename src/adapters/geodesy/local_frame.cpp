#include "local_frame.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace tma::geodesy {
namespace {

constexpr double kPiD = 3.14159265358979323846;
constexpr double kDegToRadD = kPiD / 180.0;

// Heights between the Dead Sea shore and well above any airliner: a value outside this is
// a unit or parsing error rather than an aircraft.
constexpr double kMinHeightM = -1000.0;
constexpr double kMaxHeightM = 100000.0;

void check_origin(double lat_deg, double lon_deg, double height_m) {
  if (!(lat_deg >= -90.0 && lat_deg <= 90.0)) {
    throw std::invalid_argument("local frame: reference latitude " + std::to_string(lat_deg) +
                                " deg is outside [-90, 90]");
  }
  if (!(lon_deg >= -180.0 && lon_deg <= 180.0)) {
    throw std::invalid_argument("local frame: reference longitude " + std::to_string(lon_deg) +
                                " deg is outside [-180, 180]");
  }
  if (!(height_m >= kMinHeightM && height_m <= kMaxHeightM)) {
    throw std::invalid_argument("local frame: field elevation " + std::to_string(height_m) +
                                " m is outside [-1000, 100000]");
  }
}

} // namespace

LocalFrame::LocalFrame(double ref_lat_deg, double ref_lon_deg, double field_elevation_m) {
  check_origin(ref_lat_deg, ref_lon_deg, field_elevation_m);
  cartesian_.Reset(ref_lat_deg, ref_lon_deg, field_elevation_m);
}

LocalPoint LocalFrame::to_enu(const Geodetic& p) const {
  LocalPoint out;
  cartesian_.Forward(p.lat_deg, p.lon_deg, p.height_m, out.x_m, out.y_m, out.z_m);
  return out;
}

Geodetic LocalFrame::from_enu(const LocalPoint& p) const {
  Geodetic out;
  cartesian_.Reverse(p.x_m, p.y_m, p.z_m, out.lat_deg, out.lon_deg, out.height_m);
  return out;
}

LocalPoint LocalFrame::to_model(const Geodetic& p) const {
  LocalPoint foot = to_enu({p.lat_deg, p.lon_deg, field_elevation_m()});
  foot.z_m = p.height_m - field_elevation_m();
  return foot;
}

Geodetic LocalFrame::from_model(const LocalPoint& p) const {
  // Find the point at field elevation whose ENU x/y are (x, y): walk along the frame's z
  // until the height is the field's. The height changes with z at the cosine of the tilt
  // between the two verticals (under 1 deg in a TMA), so each step cuts the error by
  // more than 1e4; four steps reach well under a millimetre even 500 km out.
  const double h0 = field_elevation_m();
  LocalPoint enu{p.x_m, p.y_m, 0.0};
  Geodetic foot = from_enu(enu);
  for (int i = 0; i < 4; ++i) {
    enu.z_m += h0 - foot.height_m;
    foot = from_enu(enu);
  }
  foot.height_m = h0 + p.z_m;
  return foot;
}

// A horizontal direction at the point, (east, north) in its own axes, lands in the frame's
// x/y through the top-left 2x2 block of GeographicLib's rotation M (row-major; M takes the
// point's east-north-up axes to the frame's axes). Its z part is dropped: the model's
// heading is the direction in the frame's horizontal plane.
std::array<double, 4> LocalFrame::horizontal_rotation(double lat_deg, double lon_deg) const {
  std::vector<double> m(9);
  double x = 0, y = 0, z = 0;
  cartesian_.Forward(lat_deg, lon_deg, field_elevation_m(), x, y, z, m);
  return {m[0], m[1], m[3], m[4]};
}

double LocalFrame::true_course_to_chi_rad(double lat_deg, double lon_deg, double course_true_deg) const {
  const std::array<double, 4> a = horizontal_rotation(lat_deg, lon_deg);
  const double psi = course_true_deg * kDegToRadD;
  const double east = std::sin(psi), north = std::cos(psi);
  return std::atan2(a[2] * east + a[3] * north, a[0] * east + a[1] * north);
}

double LocalFrame::chi_to_true_course_deg(double lat_deg, double lon_deg, double chi_rad) const {
  // The exact inverse of the map above: solve the 2x2 system rather than transpose M, whose
  // transpose would mix in the frame's vertical and miss by ~1e-4 deg at 50 km.
  const std::array<double, 4> a = horizontal_rotation(lat_deg, lon_deg);
  const double vx = std::cos(chi_rad), vy = std::sin(chi_rad);
  const double det = a[0] * a[3] - a[1] * a[2];
  const double east = (a[3] * vx - a[1] * vy) / det;
  const double north = (-a[2] * vx + a[0] * vy) / det;
  double psi_deg = std::atan2(east, north) / kDegToRadD;
  if (psi_deg < 0) psi_deg += 360.0;
  return psi_deg;
}

LocalFrame make_local_frame(const Airport& airport) {
  return LocalFrame(airport.ref_lat_deg, airport.ref_lon_deg, airport.elevation_m);
}

} // namespace tma::geodesy
