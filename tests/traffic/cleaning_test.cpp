// Track cleaning on synthetic tracks: order and duplicates, impossible jumps, derived course
// and speed, TAS with wind, altitude gaps, role from the shape.
#include <gtest/gtest.h>

#include <cmath>

#include "adapters/traffic/kinematics.hpp"
#include "adapters/traffic/role_inference.hpp"
#include "adapters/traffic/track_cleaner.hpp"
#include "test_tracks.hpp"

namespace tma::traffic {
namespace {

using test::point_at;
using test::straight_track;
using test::test_frame;

constexpr double kPiD = 3.14159265358979323846;

TEST(TrafficCleaning, SortsAndDropsDuplicates) {
  const auto f = test_frame();
  Track t = straight_track(f, 0, 0, 1000, 0, 100, 10, 6);
  std::swap(t.points[1], t.points[4]);
  t.points.push_back(t.points[2]);
  RejectionLog log;
  ASSERT_TRUE(clean_track(t, f, CleaningSettings{}, log));
  ASSERT_EQ(t.points.size(), 6u);
  for (std::size_t i = 1; i < t.points.size(); ++i) EXPECT_LT(t.points[i - 1].time_s, t.points[i].time_s);
  EXPECT_EQ(log.count(Reject::DuplicateTime), 1u);
  EXPECT_EQ(log.total(), 1u);
}

TEST(TrafficCleaning, RejectsASpikeInPosition) {
  const auto f = test_frame();
  Track t = straight_track(f, -20000, 0, 1000, 0, 100, 10, 10);
  const double t5 = t.points[5].time_s;
  t.points[5] = point_at(f, t5, -20000 + 5000, 20000, 1000);  // 20 km off in 10 s
  RejectionLog log;
  ASSERT_TRUE(clean_track(t, f, CleaningSettings{}, log));
  EXPECT_EQ(log.count(Reject::HorizontalJump), 1u);
  ASSERT_EQ(t.points.size(), 9u);
  for (const TrackPoint& p : t.points) EXPECT_NE(p.time_s, t5);
}

TEST(TrafficCleaning, RejectsASpikeInAltitudeAndAFirstPointSpike) {
  const auto f = test_frame();
  Track t = straight_track(f, -20000, 0, 1000, 0, 100, 10, 10);
  t.points[4].altitude_msl_m += 3000;                                 // 300 m/s climb and back
  t.points[0] = point_at(f, t.points[0].time_s, 30000, 30000, 1000);  // a bad first fix
  RejectionLog log;
  ASSERT_TRUE(clean_track(t, f, CleaningSettings{}, log));
  EXPECT_EQ(log.count(Reject::VerticalJump), 1u);
  EXPECT_EQ(log.count(Reject::HorizontalJump), 1u);
  EXPECT_EQ(t.points.size(), 8u);
}

// A lasting offset (two sources, or a bad fix before it) must not cost the rest of the
// flight: only the points until the new position is reachable at the speed limit.
TEST(TrafficCleaning, LastingStepCostsOnlyThePointsUntilReachable) {
  const auto f = test_frame();
  Track t = straight_track(f, -20000, 0, 1000, 0, 100, 10, 12);
  for (std::size_t i = 6; i < t.points.size(); ++i) {
    t.points[i] = point_at(f, t.points[i].time_s, -20000 + 1000.0 * static_cast<double>(i), 15000, 1000);
  }
  RejectionLog log;
  ASSERT_TRUE(clean_track(t, f, CleaningSettings{}, log));
  // 15 km north: reachable from point 5 at 400 m/s after 40 s (point 9), so 6, 7, 8 go.
  EXPECT_EQ(log.count(Reject::HorizontalJump), 3u);
  EXPECT_EQ(t.points.size(), 9u);
}

// A run of fixes with compressed times (they move at 1,400 m/s) falls out as a whole.
TEST(TrafficCleaning, RejectsARunOfImpossibleFixes) {
  const auto f = test_frame();
  Track t = straight_track(f, -20000, 0, 1000, 0, 100, 10, 30);
  for (std::size_t i = 0; i < 6; ++i) {
    t.points[i] = point_at(f, t.points[i].time_s, -90000 + 14000.0 * static_cast<double>(i), 40000, 5000);
  }
  RejectionLog log;
  ASSERT_TRUE(clean_track(t, f, CleaningSettings{}, log));
  EXPECT_EQ(log.count(Reject::HorizontalJump), 6u) << log.summary();
  EXPECT_EQ(t.points.size(), 24u);
  for (const TrackPoint& p : t.points) EXPECT_LT(p.ground_speed_mps, 400);
}

TEST(TrafficCleaning, RejectsValuesOutOfRange) {
  const auto f = test_frame();
  Track t = straight_track(f, 0, 0, 1000, 0, 100, 10, 6);
  t.points[2].altitude_msl_m = 30000;
  t.points[3].ground_speed_mps = 1500;  // the Heathrow file has 2,900 kt rows
  RejectionLog log;
  ASSERT_TRUE(clean_track(t, f, CleaningSettings{}, log));
  EXPECT_EQ(log.count(Reject::AltitudeOutOfRange), 1u);
  EXPECT_EQ(log.count(Reject::GroundSpeedOutOfRange), 1u);
  // The values go, the points stay: the altitude is filled, the speed derived.
  ASSERT_EQ(t.points.size(), 6u);
  EXPECT_NEAR(t.points[2].altitude_msl_m, f.field_elevation_m() + 1000, 1e-6);
  EXPECT_TRUE(t.points[2].derived & kDerivedAltitude);
  EXPECT_NEAR(t.points[3].ground_speed_mps, 100, 1e-3);
  EXPECT_TRUE(t.points[3].derived & kDerivedGroundSpeed);
}

TEST(TrafficCleaning, DerivesCourseAndSpeedWhereTheSourceHasNone) {
  const auto f = test_frame();
  for (double chi : {0.0, kPiD / 2, 3.0, -2.0}) {
    Track t = straight_track(f, 1000, -2000, 1000, chi, 120, 60, 5);
    RejectionLog log;
    ASSERT_TRUE(clean_track(t, f, CleaningSettings{}, log));
    for (const TrackPoint& p : t.points) {
      EXPECT_NEAR(std::remainder(p.track_chi_rad - chi, 2 * kPiD), 0.0, 1e-6);
      EXPECT_NEAR(p.ground_speed_mps, 120.0, 1e-3);
      EXPECT_NEAR(p.vertical_rate_mps, 0.0, 1e-6);
      EXPECT_TRUE(p.derived & kDerivedTrack);
      EXPECT_NEAR(p.tas_mps, 120.0, 1e-3);  // no wind
    }
  }
}

TEST(TrafficCleaning, KeepsTheSourceCourse) {
  const auto f = test_frame();
  Track t = straight_track(f, 0, 0, 1000, 0, 100, 10, 4);
  for (TrackPoint& p : t.points) p.track_true_deg = 80.0;  // the source says 80, positions say 90
  RejectionLog log;
  ASSERT_TRUE(clean_track(t, f, CleaningSettings{}, log));
  for (const TrackPoint& p : t.points) {
    EXPECT_NEAR(p.track_chi_rad, 10.0 * kPiD / 180.0, 1e-3);
    EXPECT_FALSE(p.derived & kDerivedTrack);
  }
}

TEST(TrafficCleaning, TrueAirspeedWithTheNominalWind) {
  Track t;
  TrackPoint p;
  p.track_chi_rad = 0;  // east
  p.ground_speed_mps = 100;
  p.vertical_rate_mps = 0;
  t.points = {p};
  compute_air_data(t, 20, 0);  // 20 m/s towards east: a tailwind
  EXPECT_NEAR(t.points[0].tas_mps, 80.0, 1e-9);
  EXPECT_NEAR(t.points[0].heading_chi_rad, 0.0, 1e-12);
  compute_air_data(t, 0, 10);  // wind towards north: the aircraft points a little south
  EXPECT_NEAR(t.points[0].tas_mps, std::hypot(100.0, 10.0), 1e-9);
  EXPECT_NEAR(t.points[0].heading_chi_rad, std::atan2(-10.0, 100.0), 1e-12);
  t.points[0].vertical_rate_mps = 10;  // TAS is along the flight path
  compute_air_data(t, 0, 0);
  EXPECT_NEAR(t.points[0].tas_mps, std::hypot(100.0, 10.0), 1e-9);
}

TEST(TrafficCleaning, FillsAltitudeGapsAndDropsUnfilledEnds) {
  const auto f = test_frame();
  Track t = straight_track(f, 0, 0, 1000, 0, 100, 10, 7);
  for (int i = 0; i < 7; ++i) t.points[static_cast<std::size_t>(i)].altitude_msl_m = 1000.0 + 100.0 * i;
  t.points[0].altitude_msl_m = kUnknown;
  t.points[3].altitude_msl_m = kUnknown;
  RejectionLog log;
  ASSERT_TRUE(clean_track(t, f, CleaningSettings{}, log));
  EXPECT_EQ(log.count(Reject::UnfilledAltitude), 1u);
  ASSERT_EQ(t.points.size(), 6u);
  EXPECT_NEAR(t.points[2].altitude_msl_m, 1300.0, 1e-9);
  EXPECT_NEAR(t.points[2].z_m, 1300.0 - f.field_elevation_m(), 1e-9);
  EXPECT_TRUE(t.points[2].derived & kDerivedAltitude);
  EXPECT_NEAR(t.points[2].vertical_rate_mps, 10.0, 1e-6);
}

TEST(TrafficCleaning, TooFewPointsDropsTheTrack) {
  const auto f = test_frame();
  std::vector<Track> tracks{straight_track(f, 0, 0, 1000, 0, 100, 10, 1), straight_track(f, 0, 0, 1000, 0, 100, 10, 3)};
  RejectionLog log;
  clean_tracks(tracks, f, CleaningSettings{}, log);
  EXPECT_EQ(tracks.size(), 1u);
  EXPECT_EQ(log.count(Reject::TooFewPoints), 1u);
}

TEST(TrafficCleaning, RoleFromTheShape) {
  const auto f = test_frame();
  // Descending towards the field from 40 km west: an arrival.
  Track arr = straight_track(f, -40000, 0, 0, 0, 100, 20, 20);
  for (std::size_t i = 0; i < arr.points.size(); ++i) {
    arr.points[i].altitude_msl_m = 3000.0 - 150.0 * static_cast<double>(i);
  }
  RejectionLog log;
  ASSERT_TRUE(clean_track(arr, f, CleaningSettings{}, log));
  EXPECT_EQ(arr.role, TrackRole::Arrival);
  EXPECT_EQ(arr.role_source, RoleSource::TrackShape);
  // The same flown backwards: a departure.
  Track dep = straight_track(f, 0, 0, 0, kPiD, 100, 20, 20);
  for (std::size_t i = 0; i < dep.points.size(); ++i) {
    dep.points[i].altitude_msl_m = 200.0 + 150.0 * static_cast<double>(i);
  }
  ASSERT_TRUE(clean_track(dep, f, CleaningSettings{}, log));
  EXPECT_EQ(dep.role, TrackRole::Departure);
  // A record's role is kept as it is.
  Track rec = straight_track(f, 0, 0, 0, kPiD, 100, 20, 20);
  rec.role = TrackRole::Arrival;
  rec.role_source = RoleSource::FlightRecord;
  ASSERT_TRUE(clean_track(rec, f, CleaningSettings{}, log));
  EXPECT_EQ(rec.role, TrackRole::Arrival);
  EXPECT_EQ(rec.role_source, RoleSource::FlightRecord);
  // Low near the field at both ends (a circuit): unknown.
  Track circuit = straight_track(f, -2000, 0, 300, 0, 60, 10, 8);
  ASSERT_TRUE(clean_track(circuit, f, CleaningSettings{}, log));
  EXPECT_EQ(circuit.role, TrackRole::Unknown);
}

} // namespace
} // namespace tma::traffic
