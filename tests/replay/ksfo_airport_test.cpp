// Shadow mode's frame: the service's config/airports/ksfo.yaml is the airport tma-replay builds
// from OurAirports for KSFO (28L, 1R, 50 km), so the replay's local x/y/z are the service's.
#include <gtest/gtest.h>

#include <cmath>

#include "adapters/config/airport_config.hpp"
#include "adapters/traffic/ourairports.hpp"

namespace tma {
namespace {

TEST(ReplayAirport, KsfoConfigIsTheOurAirportsFrame) {
  traffic::AirportOptions o;
  o.arrival_runway = "28L";
  o.departure_runway = "1R";
  o.tma_radius_m = 50000;
  const Airport from_csv = traffic::load_ourairports_airport(
      std::string(TMA_SHARED_DATA_DIR) + "/airports/ourairports-runways.csv", "KSFO", o);
  const Airport from_yaml = config::load_airport_config(std::string(TMA_SOURCE_DIR) + "/config/airports/ksfo.yaml");
  // 1e-8 deg is about a millimetre.
  EXPECT_NEAR(from_yaml.ref_lat_deg, from_csv.ref_lat_deg, 1e-8);
  EXPECT_NEAR(from_yaml.ref_lon_deg, from_csv.ref_lon_deg, 1e-8);
  EXPECT_NEAR(from_yaml.elevation_m, from_csv.elevation_m, 1e-3);
  EXPECT_EQ(from_yaml.tma_radius_m, from_csv.tma_radius_m);
  EXPECT_EQ(from_yaml.arrival_runway, from_csv.arrival_runway);
  EXPECT_EQ(from_yaml.departure_runway, from_csv.departure_runway);
  ASSERT_EQ(from_yaml.runways.size(), from_csv.runways.size());
  for (std::size_t i = 0; i < from_csv.runways.size(); ++i) {
    const Runway& y = from_yaml.runways[i];
    const Runway& c = from_csv.runways[i];
    EXPECT_EQ(y.name, c.name);
    EXPECT_NEAR(y.threshold_x_m, c.threshold_x_m, 0.01) << c.name;
    EXPECT_NEAR(y.threshold_y_m, c.threshold_y_m, 0.01) << c.name;
    EXPECT_NEAR(std::remainder(y.landing_chi_rad - c.landing_chi_rad, 2 * 3.14159265358979), 0.0, 1e-6) << c.name;
    EXPECT_NEAR(y.length_m, c.length_m, 0.01) << c.name;
  }
}

}  // namespace
}  // namespace tma
