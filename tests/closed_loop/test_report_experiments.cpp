// The report's low-fuel pair and, shortened, its congested arrival schedule (issue 18), as
// the model flies them with no priorities and no runway management, on the test profile:
// both of the pair land with no loss of separation and the low-fuel one with fuel left; the
// first congested arrivals all land with none. tools/report-experiments runs the full sets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim_run.hpp"

namespace tma::sim {
namespace {

SimOptions options(const std::string& scenario, std::uint64_t seed) {
  SimOptions o;
  o.scenario_path = std::string(TMA_SOURCE_DIR) + "/config/scenarios/" + scenario;
  o.solver_path = std::string(TMA_SOURCE_DIR) + "/config/solver/test.yaml";
  o.solver.seed = seed;
  o.plant_seed = 100 + seed;
  o.solver.threads = 2;
  o.write_files = false;
  return o;
}

const AircraftResult& find(const SimResult& r, const std::string& id) {
  for (const AircraftResult& a : r.aircraft) {
    if (a.id == id) return a;
  }
  throw std::out_of_range("no aircraft " + id);
}

// LOWFUEL enters with 200 kg: it must land before its fuel runs out (the plant fails it
// "out of fuel" at OEW), and with the fuel it started with less what it burnt.
TEST(ReportExperiments, LowFuelPairBothLandSeparatedWithFuelLeft) {
  for (std::uint64_t seed : {1u, 2u}) {
    const SimResult r = simulate(options("low_fuel_pair.yaml", seed), nullptr);
    ASSERT_EQ(r.aircraft.size(), 2u);
    EXPECT_EQ(r.separation_losses, 0) << "seed " << seed;
    for (const AircraftResult& a : r.aircraft) {
      EXPECT_EQ(a.outcome, Outcome::Landed) << a.id << " seed " << seed << " " << a.failure;
      EXPECT_EQ(a.envelope_violations, 0) << a.id << " seed " << seed;
    }
    const AircraftResult& low = find(r, "LOWFUEL");
    EXPECT_GT(low.fuel_remaining_kg, 0.0) << "seed " << seed;
    EXPECT_NEAR(low.fuel_remaining_kg, 200.0 - low.fuel_kg, 0.5) << "seed " << seed;
    // They came within two minima (the pair meets at the join point): the test would pass
    // trivially if they never shared the airspace.
    EXPECT_LT(low.min_distance_m, 2.0 * 5556.0) << "seed " << seed;
  }
}

// With the landing sequence (runway management, issue 18 item 4) the low-fuel aircraft
// lands first: the pair's estimates at the threshold are equal (mirror images), so without
// its priority the sequence would put HIGHFUEL first (equal estimates go by id). The other
// waits on a stretched path, not in a loop: it burns at most 1.5 times its reference
// flight's fuel (without the sequence, on this profile, the second looped near the join
// point and burnt 2-3 times it).
TEST(ReportExperiments, WithTheLandingSequenceTheLowFuelAircraftLandsFirstAndTheOtherWaitsWithoutALoop) {
  for (std::uint64_t seed : {1u, 2u}) {
    SimOptions o = options("low_fuel_pair.yaml", seed);
    o.solver.sequencing = true;
    const SimResult r = simulate(o, nullptr);
    EXPECT_EQ(r.separation_losses, 0) << "seed " << seed;
    const AircraftResult& low = find(r, "LOWFUEL");
    const AircraftResult& high = find(r, "HIGHFUEL");
    ASSERT_EQ(low.outcome, Outcome::Landed) << "seed " << seed << " " << low.failure;
    ASSERT_EQ(high.outcome, Outcome::Landed) << "seed " << seed << " " << high.failure;
    EXPECT_LT(low.finish_step, high.finish_step) << "seed " << seed;
    ASSERT_TRUE(high.reference.reached);
    EXPECT_LT(high.fuel_kg, 1.5 * high.reference.fuel_kg) << "seed " << seed;
    EXPECT_LT(low.min_distance_m, 2.0 * 5556.0) << "seed " << seed;
  }
}

// The first 8 of the 24 congested arrivals (entering over the first 27 steps from all
// round the boundary): all land, none loses separation or leaves its envelope.
TEST(ReportExperiments, FirstCongestedArrivalsAllLandSeparated) {
  SimOptions o = options("congested_arrivals.yaml", 1);
  o.first_aircraft = 8;
  const SimResult r = simulate(o, nullptr);
  ASSERT_EQ(r.aircraft.size(), 8u);
  EXPECT_EQ(r.landed, 8);
  EXPECT_EQ(r.separation_losses, 0);
  double closest = std::numeric_limits<double>::infinity();
  for (const AircraftResult& a : r.aircraft) {
    EXPECT_EQ(a.outcome, Outcome::Landed) << a.id << " " << a.failure;
    EXPECT_EQ(a.envelope_violations, 0) << a.id;
    closest = std::min(closest, a.min_distance_m);
  }
  // Dense enough that the separation constraint had work to do (within two minima).
  EXPECT_LT(closest, 2.0 * 5556.0);
}

}  // namespace
}  // namespace tma::sim
