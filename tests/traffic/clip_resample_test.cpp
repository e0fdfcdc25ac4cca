// TMA clipping (entry and exit on the circle) and resampling (aligned ticks, headings on the
// circle, gaps).
#include <gtest/gtest.h>

#include <cmath>

#include "adapters/traffic/core_conversion.hpp"
#include "adapters/traffic/resample.hpp"
#include "adapters/traffic/tma_clip.hpp"
#include "adapters/traffic/track_cleaner.hpp"
#include "test_tracks.hpp"

namespace tma::traffic {
namespace {

using test::straight_track;
using test::test_frame;

constexpr double kPiD = 3.14159265358979323846;

Track cleaned(Track t) {
  RejectionLog log;
  EXPECT_TRUE(clean_track(t, test_frame(), CleaningSettings{}, log));
  return t;
}

TEST(TrafficClip, EntryAndExitOnTheCircle) {
  // Eastbound 10 km north of the ARP, 100 m/s, a point every 60 s from x = -60 km.
  const Track t = cleaned(straight_track(test_frame(), -60000, 10000, 3000, 0, 100, 60, 21));
  const auto p = clip_to_tma(t, 50000);
  ASSERT_TRUE(p);
  const double x_cross = std::sqrt(50000.0 * 50000.0 - 10000.0 * 10000.0);
  EXPECT_FALSE(p->starts_inside);
  EXPECT_FALSE(p->ends_inside);
  EXPECT_NEAR(p->entry.x_m, -x_cross, 1e-3);
  EXPECT_NEAR(p->entry.y_m, 10000, 1e-3);
  EXPECT_NEAR(p->entry_time_s, t.points.front().time_s + (60000 - x_cross) / 100, 1e-6);
  EXPECT_NEAR(p->exit.x_m, x_cross, 1e-3);
  EXPECT_NEAR(p->exit_time_s, t.points.front().time_s + (60000 + x_cross) / 100, 1e-6);
  EXPECT_TRUE(p->entry.derived & kInterpolated);
  EXPECT_DOUBLE_EQ(p->track.points.front().time_s, p->entry_time_s);
  EXPECT_DOUBLE_EQ(p->track.points.back().time_s, p->exit_time_s);
  for (const TrackPoint& q : p->track.points) EXPECT_LE(std::hypot(q.x_m, q.y_m), 50000 + 1e-3);
}

TEST(TrafficClip, TrackStartingInsideAndTrackNeverInside) {
  const Track dep = cleaned(straight_track(test_frame(), 0, 0, 500, 1.0, 100, 60, 15));
  const auto p = clip_to_tma(dep, 50000);
  ASSERT_TRUE(p);
  EXPECT_TRUE(p->starts_inside);
  EXPECT_DOUBLE_EQ(p->entry_time_s, dep.points.front().time_s);
  EXPECT_FALSE(p->ends_inside);
  EXPECT_NEAR(std::hypot(p->exit.x_m, p->exit.y_m), 50000, 1e-3);

  const Track far = cleaned(straight_track(test_frame(), -90000, 60000, 9000, 0, 200, 60, 15));
  EXPECT_FALSE(clip_to_tma(far, 50000));
}

TEST(TrafficResample, AlignedTicksAndValues) {
  const Track t = cleaned(straight_track(test_frame(), 0, 0, 1000, 0, 100, 7, 10));
  const Track r = resample(t, {10.0, 300.0});
  ASSERT_FALSE(r.points.empty());
  for (const TrackPoint& p : r.points) {
    EXPECT_DOUBLE_EQ(std::fmod(p.time_s, 10.0), 0.0);
    EXPECT_GE(p.time_s, t.points.front().time_s);
    EXPECT_LE(p.time_s, t.points.back().time_s);
    EXPECT_NEAR(p.x_m, 100.0 * (p.time_s - t.points.front().time_s), 1e-3);
  }
  EXPECT_EQ(r.points.size(), 7u);  // 63 s of track from 1.6e9: ticks at +0, +10, ..., +60
  EXPECT_THROW(resample(t, {0.0, 300.0}), std::invalid_argument);
}

TEST(TrafficResample, HeadingsInterpolateOnTheCircle) {
  Track t;
  TrackPoint a, b;
  a.time_s = 100;
  b.time_s = 120;
  a.heading_chi_rad = a.track_chi_rad = 179.0 * kPiD / 180.0;
  b.heading_chi_rad = b.track_chi_rad = -179.0 * kPiD / 180.0;
  a.track_true_deg = 350;
  b.track_true_deg = 10;
  t.points = {a, b};
  const Track r = resample(t, {10.0, 300.0});
  ASSERT_EQ(r.points.size(), 3u);
  EXPECT_NEAR(std::fabs(r.points[1].heading_chi_rad), kPiD, 1e-9);  // through 180, not 0
  EXPECT_NEAR(std::fabs(r.points[1].track_chi_rad), kPiD, 1e-9);
  EXPECT_NEAR(std::remainder(r.points[1].track_true_deg, 360.0), 0.0, 1e-9);
}

TEST(TrafficResample, NoPointsInsideALongGap) {
  Track t = cleaned(straight_track(test_frame(), 0, 0, 1000, 0, 100, 10, 4));
  Track late = cleaned(straight_track(test_frame(), 0, 0, 1000, 0, 100, 10, 4));
  for (TrackPoint& p : late.points) {
    p.time_s += 1000;
    t.points.push_back(p);
  }
  const Track r = resample(t, {10.0, 300.0});
  EXPECT_EQ(r.points.size(), 8u);  // 4 + 4, nothing in the 970 s between
}

TEST(TrafficCore, ToAircraftState) {
  TrackPoint p;
  p.x_m = 1000;
  p.y_m = -2000;
  p.z_m = 900;
  p.tas_mps = 120;
  p.heading_chi_rad = 1.5;
  p.ground_speed_mps = 130;
  p.track_chi_rad = 1.4;
  const AircraftState s = to_aircraft_state(p, 62500);
  EXPECT_FLOAT_EQ(s.x_m, 1000);
  EXPECT_FLOAT_EQ(s.z_m, 900);
  EXPECT_FLOAT_EQ(s.tas_mps, 120);
  EXPECT_FLOAT_EQ(s.chi_rad, 1.5);
  EXPECT_FLOAT_EQ(s.mass_kg, 62500);
  EXPECT_EQ(to_core_role(TrackRole::Departure), Role::Departure);
  EXPECT_FALSE(to_core_role(TrackRole::Unknown));
}

} // namespace
} // namespace tma::traffic
