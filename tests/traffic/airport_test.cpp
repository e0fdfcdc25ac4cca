// Airports from OurAirports' runways.csv: reference point, runway ends in the local frame,
// displaced thresholds, runways in use.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "adapters/geodesy/local_frame.hpp"
#include "adapters/traffic/ourairports.hpp"

namespace tma::traffic {
namespace {

constexpr double kPiD = 3.14159265358979323846;
const std::string kRunways = std::string(TMA_SHARED_DATA_DIR) + "/airports/ourairports-runways.csv";

double compass_of_chi_deg(double chi_rad) {
  const double psi = std::fmod(90.0 - chi_rad * 180.0 / kPiD, 360.0);
  return psi < 0 ? psi + 360.0 : psi;
}

TEST(TrafficAirport, KsfoRunwaysAndReferencePoint) {
  AirportOptions o;
  o.arrival_runway = "28L";
  o.departure_runway = "1R";
  o.tma_radius_m = 50000;
  const Airport a = load_ourairports_airport(kRunways, "KSFO", o);
  EXPECT_EQ(a.name, "KSFO");
  ASSERT_EQ(a.runways.size(), 8u);
  // The FAA ARP is 37.618806 N, 122.375417 W; the mean of the runway ends is within 1 km.
  EXPECT_NEAR(a.ref_lat_deg, 37.6188, 0.01);
  EXPECT_NEAR(a.ref_lon_deg, -122.3754, 0.01);
  EXPECT_NEAR(a.elevation_m, 13 * 0.3048, 1e-9);  // the highest runway end (28L/28R, 13 ft)
  EXPECT_FLOAT_EQ(a.tma_radius_m, 50000.0f);
  EXPECT_EQ(a.arrival_runway, "28L");
  EXPECT_EQ(a.departure_runway, "1R");

  // 28L: end at 37.61172 N, 122.358367 W, true heading 298, threshold displaced 300 ft, runway
  // 11,381 ft.
  const Runway& r = a.runway("28L");
  EXPECT_NEAR(compass_of_chi_deg(r.landing_chi_rad), 298.0, 1.0);
  const geodesy::LocalFrame f = geodesy::make_local_frame(a);
  const geodesy::LocalPoint end = f.to_model({37.61172, -122.358367, a.elevation_m});
  EXPECT_NEAR(std::hypot(r.threshold_x_m - end.x_m, r.threshold_y_m - end.y_m), 300 * 0.3048, 0.5);
  EXPECT_NEAR(r.length_m, (11381 - 300) * 0.3048, 0.005 * 11381 * 0.3048);
  // The threshold is moved along the runway, towards the other end: into the landing direction.
  const double along = (r.threshold_x_m - end.x_m) * std::cos(r.landing_chi_rad) +
                       (r.threshold_y_m - end.y_m) * std::sin(r.landing_chi_rad);
  EXPECT_NEAR(along, 300 * 0.3048, 0.5);
  // 10R has no displaced threshold: its threshold is its end.
  const geodesy::LocalPoint end10r = f.to_model({37.626298, -122.393124, a.elevation_m});
  EXPECT_NEAR(a.runway("10R").threshold_x_m, end10r.x_m, 0.01);
  EXPECT_NEAR(compass_of_chi_deg(a.runway("1R").landing_chi_rad), 28.0, 1.0);
}

TEST(TrafficAirport, EgkkAndAnOverriddenReferencePoint) {
  AirportOptions o;
  o.arrival_runway = "26L";
  o.departure_runway = "26L";
  o.ref_lat_deg = 51.148056;  // Gatwick's AIP ARP
  o.ref_lon_deg = -0.190278;
  o.elevation_m = 202 * 0.3048;
  const Airport a = load_ourairports_airport(kRunways, "EGKK", o);
  EXPECT_DOUBLE_EQ(a.ref_lat_deg, 51.148056);
  EXPECT_DOUBLE_EQ(a.elevation_m, 202 * 0.3048);
  ASSERT_EQ(a.runways.size(), 4u);
  EXPECT_NEAR(compass_of_chi_deg(a.runway("26L").landing_chi_rad), 258.0, 1.0);
  EXPECT_NEAR(compass_of_chi_deg(a.runway("08R").landing_chi_rad), 78.0, 1.0);
  // The runway frame (SPEC C5): a point 5 km out on the 26L approach is at x ~ 5 km, y ~ 0.
  const Runway& r = a.runway("26L");
  const real out_x = r.threshold_x_m - 5000.0f * std::cos(r.landing_chi_rad);
  const real out_y = r.threshold_y_m - 5000.0f * std::sin(r.landing_chi_rad);
  const RunwayPoint rp = to_runway_frame(r.frame(), out_x, out_y);
  EXPECT_NEAR(rp.x_m, 5000.0f, 0.5f);
  EXPECT_NEAR(rp.y_m, 0.0f, 0.5f);
}

TEST(TrafficAirport, ErrorsNameTheFileCodeAndRunways) {
  try {
    load_ourairports_airport(kRunways, "ZZZZ");
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ZZZZ"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("ourairports-runways.csv"), std::string::npos);
  }
  AirportOptions o;
  o.arrival_runway = "27";
  try {
    load_ourairports_airport(kRunways, "KSFO", o);
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'27'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("28L"), std::string::npos);
  }
  EXPECT_THROW(load_ourairports_airport("/nonexistent/runways.csv", "KSFO"), std::runtime_error);
}

} // namespace
} // namespace tma::traffic
