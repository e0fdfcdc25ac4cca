// Each cost term is 1 at its best and 0 at its worst (SPEC E2-E8), with the report's
// examples (J^D_1 is 0.5 at 90 degrees), and stays in [0, 1] on random states by its own
// formula, not by a clamp.
#include <gtest/gtest.h>

#include <random>

#include "core/costs/arrival_heading.hpp"
#include "core/costs/departure_altitude.hpp"
#include "core/costs/departure_bearing.hpp"
#include "core/costs/departure_progress.hpp"
#include "core/costs/descent_angle.hpp"
#include "core/costs/fuel.hpp"
#include "core/costs/speed.hpp"
#include "core/objective.hpp"

namespace tma {
namespace {

constexpr real kTol = 1e-5f;

TEST(DepartureBearing, OneOnBearingHalfAtNinetyZeroOpposite) {
  const real desired = 30.0f * kDegToRad;
  const real d = 20000.0f;
  auto at = [&](real bearing_deg) {
    const real b = bearing_deg * kDegToRad;
    return departure_bearing_score(d * std::cos(b), d * std::sin(b), desired);
  };
  EXPECT_NEAR(at(30), 1.0f, kTol);
  EXPECT_NEAR(at(120), 0.5f, kTol);
  EXPECT_NEAR(at(-60), 0.5f, kTol);
  EXPECT_NEAR(at(210), 0.0f, kTol);
  EXPECT_NEAR(at(75), 0.75f, kTol);  // linear in the angle error
}

TEST(Fuel, OneForNoBurnZeroAtMaximumLinearBetween) {
  EXPECT_NEAR(fuel_score(0.0f, 120.0f), 1.0f, kTol);
  EXPECT_NEAR(fuel_score(120.0f, 120.0f), 0.0f, kTol);
  EXPECT_NEAR(fuel_score(30.0f, 120.0f), 0.75f, kTol);
}

TEST(DepartureAltitude, OneAtClosestReachableZeroAtFarthest) {
  const real z0 = 400, target = 10000, climb = 300, descent = 180;
  const int j = 3;
  EXPECT_NEAR(departure_altitude_score(z0 + j * climb, z0, target, j, climb, descent), 1.0f, kTol);
  EXPECT_NEAR(departure_altitude_score(z0 - j * descent, z0, target, j, climb, descent), 0.0f, kTol);
  // Level flight sits between, linearly in the distance.
  const real level = departure_altitude_score(z0, z0, target, j, climb, descent);
  EXPECT_NEAR(level, (j * descent) / static_cast<real>(j * (climb + descent)), kTol);
  // A target inside the reachable band: 1 exactly on it.
  EXPECT_NEAR(departure_altitude_score(900, 800, 900, j, climb, descent), 1.0f, kTol);
}

TEST(Speed, OneOnTargetZeroAtScaleLinearBetween) {
  EXPECT_NEAR(speed_score(128.6f, 128.6f, 50.0f), 1.0f, kTol);
  EXPECT_NEAR(speed_score(78.6f, 128.6f, 50.0f), 0.0f, kTol);
  EXPECT_NEAR(speed_score(153.6f, 128.6f, 50.0f), 0.5f, kTol);
}

TEST(ArrivalHeading, OneAlongFlowZeroAgainst) {
  const RunwayFrame f = make_runway_frame(1500, 0, kPi);
  const real x = 12000, y = 5000;
  const real flow = flow_heading(f, 15000.0f, x, y);
  EXPECT_NEAR(arrival_heading_score(f, 15000.0f, x, y, flow), 1.0f, kTol);
  EXPECT_NEAR(arrival_heading_score(f, 15000.0f, x, y, flow + kPi), 0.0f, 1e-4f);
  EXPECT_NEAR(arrival_heading_score(f, 15000.0f, x, y, flow + 0.5f * kPi), 0.5f, 1e-4f);
}

// A scale under pi (config/solver/cpu.yaml's 45 deg) makes small heading errors cost more:
// half the term at half the scale, nothing from the scale on, either side.
TEST(ArrivalHeading, ASmallerScaleMakesSmallErrorsCostMore) {
  const RunwayFrame f = make_runway_frame(1500, 0, kPi);
  const FlowSample flow = flow_sample_at(f, 15000.0f, 12000.0f, 5000.0f);
  const real on = flow_heading_local(f, flow), scale = 45.0f * kDegToRad;
  EXPECT_NEAR(arrival_heading_score(f, flow, on + 0.5f * scale, scale), 0.5f, 1e-4f);
  EXPECT_NEAR(arrival_heading_score(f, flow, on - 0.5f * scale, scale), 0.5f, 1e-4f);
  EXPECT_EQ(arrival_heading_score(f, flow, on + 2.0f * scale, scale), 0.0f);
  EXPECT_NEAR(arrival_heading_score(f, flow, on + 3.0f * kDegToRad, scale), 1.0f - 3.0f / 45.0f, 1e-4f);
  EXPECT_NEAR(arrival_heading_score(f, flow, on + 3.0f * kDegToRad), 1.0f - 3.0f / 180.0f, 1e-4f);  // the report's
}

TEST(DescentAngle, OneOnNominalPathZeroAtScale) {
  const RunwayFrame f = make_runway_frame(0, 0, kPi);
  const real glide = 3.0f * kDegToRad, scale = 10.0f * kDegToRad;
  const real x = 8000;  // on the axis: s = x
  EXPECT_NEAR(descent_angle_score(f, 0.0f, x, 0, x * std::tan(glide), glide, scale), 1.0f, 1e-4f);
  EXPECT_NEAR(descent_angle_score(f, 0.0f, x, 0, x * std::tan(glide + scale), glide, scale), 0.0f, 1e-4f);
  EXPECT_NEAR(descent_angle_score(f, 0.0f, x, 0, x * std::tan(glide + 0.5f * scale), glide, scale), 0.5f, 1e-4f);
}

TEST(Objective, WeightsOfTheReportGiveOneWhenEveryTermIsOne) {
  const int h = 6;
  TermSums all_one{6.0f, 6.0f, 6.0f, 6.0f};
  EXPECT_NEAR(departure_objective(DepartureWeights{}, all_one, h, 1.0f, 0.0f).total, 1.0f, kTol);
  EXPECT_NEAR(arrival_objective(ArrivalWeights{}, all_one, h, 1.0f, 1.0f).total, 1.0f, kTol);
  // With the progress and smoothness terms weighted (the flyable profiles), still 1.
  const ArrivalWeights flyable{0.25f, 0.25f, 0.10f, 0.15f, 0.15f, 0.10f};
  const CostBreakdown c = arrival_objective(flyable, all_one, h, 1.0f, 1.0f);
  EXPECT_NEAR(c.total, 1.0f, kTol);
  EXPECT_NEAR(arrival_objective(flyable, all_one, h, 1.0f, 0.0f).total, 0.85f, kTol);  // no progress
  DepartureWeights smooth_departure{0.35f, 0.10f, 0.25f, 0.20f, 0.0f, 0.10f};
  TermSums jagged = all_one;
  jagged.smooth = 0.0f;
  EXPECT_NEAR(departure_objective(smooth_departure, jagged, h, 1.0f, 0.0f).total, 0.9f, kTol);
  TermSums zero{};
  EXPECT_NEAR(departure_objective(DepartureWeights{}, zero, h, 0.0f, 0.0f).total, 0.0f, kTol);
  // Report table "coeff": bearing 0.4 alone.
  TermSums bearing_only{6.0f, 0.0f, 0.0f, 0.0f};
  EXPECT_NEAR(departure_objective(DepartureWeights{}, bearing_only, h, 0.0f, 0.0f).total, 0.4f, kTol);
}

// Random states: the unclamped terms stay within [0, 1] by their own formula and reach
// both ends; so a wrong sign or normalisation would show.
TEST(CostTerms, StayInUnitIntervalOnRandomStates) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<float> pos(-40000, 40000), ang(-kPi, kPi), alt(150, 12000);
  const RunwayFrame f = make_runway_frame(1621.7f, 355.4f, compass_deg_to_chi(257.64f));
  real lo_b = 1, hi_b = 0, lo_h = 1, hi_h = 0, lo_a = 1, hi_a = 0;
  for (int n = 0; n < 20000; ++n) {
    const real x = pos(gen), y = pos(gen);
    const real b = departure_bearing_score(x, y, ang(gen));
    const real h = arrival_heading_score(f, 15000.0f, x, y, ang(gen));
    const real z0 = alt(gen);
    const int j = 1 + n % 6;
    const real climb = 300, descent = 180;
    const real z = z0 + std::uniform_real_distribution<float>(-j * descent, j * climb)(gen);
    const real a = departure_altitude_score(z, z0, 10000, j, climb, descent);
    for (real v : {b, h, a}) {
      ASSERT_GE(v, -1e-5f);
      ASSERT_LE(v, 1.0f + 1e-5f);
    }
    lo_b = std::min(lo_b, b), hi_b = std::max(hi_b, b);
    lo_h = std::min(lo_h, h), hi_h = std::max(hi_h, h);
    lo_a = std::min(lo_a, a), hi_a = std::max(hi_a, a);
  }
  EXPECT_LT(lo_b, 0.01f);
  EXPECT_GT(hi_b, 0.99f);
  EXPECT_LT(lo_h, 0.01f);
  EXPECT_GT(hi_h, 0.99f);
  EXPECT_LT(lo_a, 0.01f);
  EXPECT_GT(hi_a, 0.99f);
}


// Departures' progress term (costs/departure_progress.hpp): the way out scores better than
// the way round, and a plan that left scores 1.
TEST(DepartureProgress, PaysForDistanceGainedTowardsTheExitPoint) {
  const real bearing = kPi;  // west
  const real radius = 30000;
  EXPECT_NEAR(exit_distance_m(-10000, 0, bearing, radius), 20000.0f, 1e-2f);
  EXPECT_NEAR(exit_distance_m(0, 0, bearing, radius), radius, 1e-2f);
  EXPECT_LT(exit_distance_m(-30001, 0, bearing, radius), 0.0f);       // left the TMA
  EXPECT_LT(exit_distance_m(0, 31000, bearing, radius), 0.0f);        // left elsewhere: still left
  const real horizon_s = 60, tas = 125;
  const real start = exit_distance_m(-10000, 0, bearing, radius);
  // Straight at the exit at the reference speed: 1; half of it: 0.5; away from it: 0.
  EXPECT_NEAR(exit_progress_score(start, start - tas * horizon_s, tas, horizon_s), 1.0f, 1e-4f);
  EXPECT_NEAR(exit_progress_score(start, start - 0.5f * tas * horizon_s, tas, horizon_s), 0.5f, 1e-4f);
  EXPECT_EQ(exit_progress_score(start, start + 1000, tas, horizon_s), 0.0f);
  EXPECT_EQ(exit_progress_score(start, start - 3 * tas * horizon_s, tas, horizon_s), 1.0f);  // tailwind
  EXPECT_EQ(exit_progress_score(start, -1.0f, tas, horizon_s), 1.0f);
  // An aircraft 10 km out on its bearing, flying a quarter circle on (tangentially) gains
  // less than one turning back to the exit: the circling case.
  const real tangential_end = exit_distance_m(-10000, 7500, bearing, radius);
  const real outward_end = exit_distance_m(-17500, 0, bearing, radius);
  EXPECT_LT(exit_progress_score(start, tangential_end, tas, horizon_s),
            exit_progress_score(start, outward_end, tas, horizon_s) - 0.5f);
}

TEST(Objective, TheDepartureProgressTermIsWeightedIn) {
  const int h = 6;
  TermSums all_one{6.0f, 6.0f, 6.0f, 6.0f};
  const DepartureWeights w{0.30f, 0.10f, 0.25f, 0.20f, 0.15f, 0.0f};
  EXPECT_NEAR(departure_objective(w, all_one, h, 1.0f, 1.0f).total, 1.0f, kTol);
  EXPECT_NEAR(departure_objective(w, all_one, h, 1.0f, 0.0f).total, 0.85f, kTol);
  EXPECT_NEAR(departure_objective(w, all_one, h, 1.0f, 0.0f).progress, 0.0f, kTol);
}

}  // namespace
}  // namespace tma
