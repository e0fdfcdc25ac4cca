// The plan-quality measures (flight_quality.hpp) on hand-made tracks: a loop is 360 deg of
// turning, height regained after the descent began and a departure's lost height are
// summed, and the climb command's steadiness is the share of steps within 1 deg.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/constants.hpp"
#include "core/flight_quality.hpp"

namespace tma {
namespace {

TrajectoryRow row(int step, real z_m, real chi_rad, real climb_deg) {
  TrajectoryRow r{};
  r.step = step;
  r.id = "A";
  r.state.z_m = z_m;
  r.state.chi_rad = chi_rad;
  r.control.climb_rad = climb_deg * kDegToRad;
  return r;
}

TEST(FlightQuality, AFullLoopIs360DegreesOfTurning) {
  std::vector<TrajectoryRow> rows;
  for (int k = 0; k <= 36; ++k) rows.push_back(row(k, 1000, static_cast<real>(k) * 10.0f * kDegToRad, 0));
  const FlightQuality q = flight_quality(Role::Arrival, rows);
  EXPECT_NEAR(q.total_turn_deg, 360.0, 0.1);
  EXPECT_EQ(q.steps, 37);
}

TEST(FlightQuality, HeadingsWrapAcrossPlusMinusPi) {
  const std::vector<TrajectoryRow> rows{row(0, 1000, 3.1f, 0), row(1, 1000, -3.1f, 0)};
  EXPECT_NEAR(flight_quality(Role::Arrival, rows).total_turn_deg, (2.0 * kPi - 6.2) * 180.0 / kPi, 0.01);
}

TEST(FlightQuality, ArrivalHeightRegainedCountsOnlyAfterTheDescentBegan) {
  // Level, a climb of 50 m before any descent (not counted), a descent, then +30 and +20.
  const std::vector<TrajectoryRow> rows{row(0, 1000, 0, 0), row(1, 1050, 0, 0), row(2, 900, 0, 0),
                                        row(3, 930, 0, 0),  row(4, 800, 0, 0),  row(5, 820, 0, 0)};
  EXPECT_NEAR(flight_quality(Role::Arrival, rows).height_reversal_m, 50.0, 1e-3);
}

TEST(FlightQuality, DepartureHeightLostIsSummed) {
  const std::vector<TrajectoryRow> rows{row(0, 400, 0, 5), row(1, 600, 0, 5), row(2, 560, 0, -2), row(3, 800, 0, 5),
                                        row(4, 790, 0, 5)};
  EXPECT_NEAR(flight_quality(Role::Departure, rows).height_reversal_m, 50.0, 1e-3);
}

TEST(FlightQuality, SteadyClimbShareCountsStepsWithin1Degree) {
  // Changes: 0.5 (steady), 2.0 (not), 1.0 (steady), 0 (steady).
  const std::vector<TrajectoryRow> rows{row(0, 0, 0, 3.0f), row(1, 0, 0, 3.5f), row(2, 0, 0, 1.5f), row(3, 0, 0, 0.5f),
                                        row(4, 0, 0, 0.5f)};
  EXPECT_NEAR(flight_quality(Role::Departure, rows).steady_climb_fraction, 0.75, 1e-9);
}

TEST(FlightQuality, RowsOfPicksOneAircraftInStepOrder) {
  std::vector<TrajectoryRow> log{row(2, 0, 0, 0), row(0, 0, 0, 0), row(1, 0, 0, 0)};
  log[1].id = "B";
  const std::vector<TrajectoryRow> a = rows_of(log, "A");
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].step, 1);
  EXPECT_EQ(a[1].step, 2);
}

} // namespace
} // namespace tma
