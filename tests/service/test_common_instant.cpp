// The optimiser plans every aircraft from one instant (issue 22, common_instant.hpp): a track
// whose sample arrived after the update took the picture is flown on to the newest sample's
// time; the others are left as they are.
#include <gtest/gtest.h>

#include <cmath>

#include "service/common_instant.hpp"

namespace tma::service {
namespace {

/// Straight on along the heading at the airspeed (the service flies the model instead).
AircraftState straight_on(const Track& t, double gap_s) {
  AircraftState s = t.state;
  s.x_m += static_cast<real>(std::cos(s.chi_rad) * s.tas_mps * gap_s);
  s.y_m += static_cast<real>(std::sin(s.chi_rad) * s.tas_mps * gap_s);
  return s;
}

Track track(const std::string& id, double time_s, real chi_rad) {
  Track t;
  t.id = id;
  t.time_s = time_s;
  t.state = AircraftState{1000.0f, 2000.0f, 3000.0f, 100.0f, chi_rad, 60000.0f};
  return t;
}

TEST(CommonInstant, ATrackACycleBehindIsDeadReckonedAlongItsHeading) {
  std::vector<Track> tracks{track("NOW", 250.0, 0.0f), track("LATE", 240.0, kPi / 2),
                            track("NOW2", 250.0, 1.0f)};
  EXPECT_EQ(bring_to_common_instant(tracks, 20.0, straight_on), 1u);
  // Heading pi/2 (SPEC C2: counter-clockwise from east) is north: 10 s at 100 m/s.
  EXPECT_NEAR(tracks[1].state.x_m, 1000.0f, 1e-3f);
  EXPECT_NEAR(tracks[1].state.y_m, 3000.0f, 1e-3f);
  EXPECT_FLOAT_EQ(tracks[1].state.z_m, 3000.0f);  // no vertical rate in the state
  EXPECT_DOUBLE_EQ(tracks[1].time_s, 250.0);
  for (int i : {0, 2}) {  // the current ones are untouched
    EXPECT_FLOAT_EQ(tracks[i].state.x_m, 1000.0f);
    EXPECT_FLOAT_EQ(tracks[i].state.y_m, 2000.0f);
  }
}

TEST(CommonInstant, AGapBeyondTheLimitIsExtrapolatedOnlyThatFar) {
  std::vector<Track> tracks{track("NOW", 300.0, 0.0f), track("OLD", 200.0, 0.0f)};
  EXPECT_EQ(bring_to_common_instant(tracks, 20.0, straight_on), 1u);
  EXPECT_NEAR(tracks[1].state.x_m, 3000.0f, 1e-3f);  // 20 s at 100 m/s east, not 100 s
  EXPECT_DOUBLE_EQ(tracks[1].time_s, 220.0);
}

TEST(CommonInstant, OneInstantAlreadyOrNoTracksMovesNothing) {
  std::vector<Track> none;
  EXPECT_EQ(bring_to_common_instant(none, 20.0, straight_on), 0u);
  std::vector<Track> same{track("A", 10.0, 0.0f), track("B", 10.0, 2.0f)};
  EXPECT_EQ(bring_to_common_instant(same, 20.0, straight_on), 0u);
  EXPECT_FLOAT_EQ(same[1].state.x_m, 1000.0f);
}

}  // namespace
}  // namespace tma::service
