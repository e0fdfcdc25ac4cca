// Readers of measured flights (QAR CSV, FDR JSON) and their dead-reckoned, sub-sampled track
// (adapters/traffic/measured_flight.hpp, measured_track.hpp), on small hand-made files.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "adapters/traffic/measured_flight.hpp"
#include "adapters/traffic/measured_track.hpp"
#include "temp_dir.hpp"

namespace tma::traffic {
namespace {

TEST(MeasuredFlight, QarReadsSiAndCountsBadRows) {
  test::TempDir dir("measured_qar");
  std::string text = "FLIGHT_TIME,ALTI_STD_FT,GRND_SPD_KT,VERT_SPD_FTMN,TRUE_AIR_SPD_KT,MASS_KG,FUEL_FLOW_KGH\n";
  for (int t = 0; t < 130; ++t) text += std::to_string(t) + ",10000,300,600,280,60000,1800\n";
  text += "130,x,300,600,280,60000,1800\n";
  const MeasuredFlight f = read_qar_csv(dir.write("q.csv", text));
  ASSERT_EQ(f.records.size(), 130u);
  EXPECT_EQ(f.rejections.count(Reject::BadNumber), 1u);
  const MeasuredRecord& r = f.records[0];
  EXPECT_NEAR(r.pressure_altitude_m, 3048, 1e-9);
  EXPECT_NEAR(r.tas_mps, 280 * 1852.0 / 3600, 1e-9);
  EXPECT_NEAR(r.vertical_rate_mps, 600 * 0.3048 / 60, 1e-9);
  EXPECT_NEAR(r.fuel_flow_kgps, 2 * 1800 / 3600.0, 1e-12);  // the column is per engine
  EXPECT_FALSE(is_known(r.heading_chi_rad));

  // Every 60 s: samples at 0, 60, 120 s, laid along +x at the ground speed.
  const auto track = measured_track(f, 0, f.records.size(), 60);
  ASSERT_EQ(track.size(), 3u);
  EXPECT_EQ(track[1].time_s, 60);
  EXPECT_NEAR(track[2].state.x_m, 120 * 300 * 1852.0 / 3600, 0.05);
  EXPECT_NEAR(track[2].state.y_m, 0, 1e-6);
  EXPECT_NEAR(measured_fuel_kg(f, 0, 120), 120.0, 1e-9);
}

TEST(MeasuredFlight, FdrJsonInTimeOrderWithHeadingFromDrift) {
  test::TempDir dir("measured_fdr");
  // Rows keyed "9" and "10" sort as text the wrong way round; heading = track - drift.
  const std::string text =
      R"({"timestamp":{"9":1000,"10":2000},"altitude":{"9":0,"10":0},"groundspeed":{"9":200,"10":200},)"
      R"("track":{"9":90,"10":90},"CAS":{"9":190,"10":190},"drift":{"9":5,"10":5},)"
      R"("weight":{"9":60000,"10":59999},"fuelflow":{"9":3600,"10":3600}})";
  const MeasuredFlight f = read_fdr_json(dir.write("f.json", text));
  ASSERT_EQ(f.records.size(), 2u);
  EXPECT_EQ(f.records[0].time_s, 1.0);
  EXPECT_NEAR(f.records[0].track_chi_rad, 0, 1e-6);                  // compass 090 = east
  EXPECT_NEAR(f.records[0].heading_chi_rad, 5 * M_PI / 180, 1e-6);   // compass 085: left of east
  EXPECT_NEAR(f.records[0].tas_mps, 190 * 1852.0 / 3600, 0.05);      // CAS = TAS at sea level
  EXPECT_NEAR(f.records[0].fuel_flow_kgps, 1.0, 1e-12);
  const auto track = measured_track(f, 0, 2, 0);
  ASSERT_EQ(track.size(), 2u);
  EXPECT_NEAR(track[1].state.x_m, 200 * 1852.0 / 3600, 1e-3);
}

TEST(MeasuredFlight, MissingColumnNamesTheFile) {
  test::TempDir dir("measured_bad");
  const auto path = dir.write("q.csv", "FLIGHT_TIME,ALTI_STD_FT\n0,1\n");
  try {
    read_qar_csv(path);
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("q.csv"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_fdr_json(dir.write("f.json", R"({"timestamp":{}})")), std::runtime_error);
}

} // namespace
} // namespace tma::traffic
