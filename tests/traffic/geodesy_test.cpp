// The local frame about an airport: GeographicLib local Cartesian, the model view with z as
// height above the field, and courses turned into the frame's axes.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "adapters/geodesy/local_frame.hpp"

namespace tma::geodesy {
namespace {

constexpr double kPiD = 3.14159265358979323846;
constexpr double kDeg = kPiD / 180.0;

TEST(TrafficGeodesy, RoundTripsEnuAndModel) {
  const LocalFrame f(37.6189, -122.3754, 4.0);
  for (double bearing_deg = 0; bearing_deg < 360; bearing_deg += 45) {
    for (double dist_m : {0.0, 1000.0, 50000.0, 200000.0}) {
      for (double z_m : {0.0, 3000.0, 11000.0}) {
        const LocalPoint m{dist_m * std::sin(bearing_deg * kDeg), dist_m * std::cos(bearing_deg * kDeg), z_m};
        const Geodetic g = f.from_model(m);
        const LocalPoint back = f.to_model(g);
        EXPECT_NEAR(back.x_m, m.x_m, 1e-4);
        EXPECT_NEAR(back.y_m, m.y_m, 1e-4);
        EXPECT_NEAR(back.z_m, m.z_m, 1e-6);
        EXPECT_NEAR(g.height_m, 4.0 + z_m, 1e-6);  // the model's z is height above the field
        const Geodetic g2 = f.from_enu(f.to_enu(g));
        EXPECT_NEAR(g2.lat_deg, g.lat_deg, 1e-10);
        EXPECT_NEAR(g2.lon_deg, g.lon_deg, 1e-10);
        EXPECT_NEAR(g2.height_m, g.height_m, 1e-5);
      }
    }
  }
}

// The tangent plane falls away from the surface by about d^2 / (2 R): 196 m at 50 km. The
// model frame must not carry that into heights, the ENU frame must (it is not flat earth).
TEST(TrafficGeodesy, TangentPlaneIsNotAHeight) {
  const LocalFrame f(37.6189, -122.3754, 4.0);
  const Geodetic g = f.from_model({50000.0, 0.0, 3000.0});
  EXPECT_NEAR(f.to_model(g).z_m, 3000.0, 1e-6);
  EXPECT_NEAR(f.to_enu(g).z_m, 3000.0 - 50000.0 * 50000.0 / (2 * 6.371e6), 2.0);
}

// Two points on the equator one degree of longitude apart: the straight-line (chord) distance
// is 2 a sin(0.5 deg), a = 6,378,137 m (WGS-84): 111,318.078 m.
TEST(TrafficGeodesy, MatchesAKnownChordDistance) {
  const LocalFrame f(0.0, 0.0, 0.0);
  const LocalPoint a = f.to_enu({0.0, -0.5, 0.0});
  const LocalPoint b = f.to_enu({0.0, 0.5, 0.0});
  const double chord = std::sqrt(std::pow(b.x_m - a.x_m, 2) + std::pow(b.y_m - a.y_m, 2) + std::pow(b.z_m - a.z_m, 2));
  EXPECT_NEAR(chord, 2 * 6378137.0 * std::sin(0.5 * kDeg), 1e-3);
}

// KSFO runway 10L/28R: OurAirports' two ends are 11,870 ft (3,618 m, its published length)
// apart; the coordinates are rounded, so 0.5 %.
TEST(TrafficGeodesy, MatchesAPublishedRunwayLength) {
  const LocalFrame f(37.6189, -122.3754, 4.0);
  const LocalPoint a = f.to_model({37.628742, -122.39341, 4.0});
  const LocalPoint b = f.to_model({37.613538, -122.35716, 4.0});
  EXPECT_NEAR(std::hypot(b.x_m - a.x_m, b.y_m - a.y_m), 11870 * 0.3048, 0.005 * 11870 * 0.3048);
}

TEST(TrafficGeodesy, CoursesTurnIntoTheFrame) {
  const LocalFrame f(37.6189, -122.3754, 4.0);
  // At the origin: chi = 90 deg - psi (SPEC C2).
  EXPECT_NEAR(f.true_course_to_chi_rad(37.6189, -122.3754, 0.0), kPiD / 2, 1e-9);
  EXPECT_NEAR(f.true_course_to_chi_rad(37.6189, -122.3754, 90.0), 0.0, 1e-9);
  EXPECT_NEAR(std::fabs(f.true_course_to_chi_rad(37.6189, -122.3754, 270.0)), kPiD, 1e-9);  // +-pi
  // 50 km east the meridian leans west by the convergence dlon sin(lat), about 0.34 deg.
  const Geodetic east = f.from_model({50000.0, 0.0, 0.0});
  const double convergence = (east.lon_deg - f.ref_lon_deg()) * kDeg * std::sin(37.6189 * kDeg);
  EXPECT_NEAR(f.true_course_to_chi_rad(east.lat_deg, east.lon_deg, 0.0) - kPiD / 2, convergence, 0.02 * convergence);
  for (double psi : {1.0, 45.0, 181.0, 359.0}) {
    const double chi = f.true_course_to_chi_rad(east.lat_deg, east.lon_deg, psi);
    EXPECT_NEAR(f.chi_to_true_course_deg(east.lat_deg, east.lon_deg, chi), psi, 1e-9);
  }
}

TEST(TrafficGeodesy, RejectsABadOrigin) {
  EXPECT_THROW(LocalFrame(91.0, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(LocalFrame(0.0, 181.0, 0.0), std::invalid_argument);
  EXPECT_THROW(LocalFrame(std::nan(""), 0.0, 0.0), std::invalid_argument);
}

} // namespace
} // namespace tma::geodesy
