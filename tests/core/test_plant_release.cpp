// The simulated tower holds a departure whose start is not clear of the traffic in the air
// and releases it at the first clear step (plant.cpp clear_for_departure).
#include <gtest/gtest.h>

#include <vector>

#include "core/entry_states.hpp"
#include "core/performance.hpp"
#include "core/plant.hpp"

namespace tma {
namespace {

struct TwoAircraft {
  Airport airport;
  Scenario scenario;
  ModelSettings model;
};

/// A departure scheduled at step 0 and an arrival flying at 360 m over the departure's
/// start (as one going around would), heading east at 80 m/s: the start is inside the
/// minima until the arrival is 3.25 NM away.
TwoAircraft overflown_departure() {
  TwoAircraft t;
  t.airport.runways.push_back(Runway{"27", 1500, 0, kPi, 3000});
  t.airport.arrival_runway = t.airport.departure_runway = "27";
  const PerformanceParams a320 = a320_performance();
  ScenarioAircraft dep;
  dep.id = "DEP";
  dep.role = Role::Departure;
  dep.initial = departure_entry_state(t.airport, a320);
  dep.desired_bearing_rad = kPi;
  ScenarioAircraft arr;
  arr.id = "ARR";
  arr.initial = dep.initial;
  arr.initial.z_m = dep.initial.z_m + 100.0f;
  arr.initial.chi_rad = 0.0f;
  arr.initial.tas_mps = 80.0f;
  arr.initial.mass_kg = 60000.0f;
  t.scenario.aircraft = {arr, dep};
  t.scenario.max_steps = 40;
  t.model.separation.planning_buffer_m = 0.25f * kNmToM;
  return t;
}

TEST(PlantRelease, ADepartureIsHeldUntilItsStartIsClear) {
  TwoAircraft t = overflown_departure();
  PlantSettings ps;
  ps.wind.kind = WindKind::None;
  Plant plant(t.airport, t.scenario, t.model, {a320_performance()}, ps);
  int released_at = -1;
  for (int step = 0; step < 30 && released_at < 0; ++step) {
    ASSERT_TRUE(plant.begin_step(step));
    if (plant.result(1).outcome == Outcome::Flying) released_at = step;
    std::vector<AppliedControl> hold(plant.flying().size(), AppliedControl{plant_hold_control(), false});
    plant.advance(hold);
    EXPECT_EQ(plant.result(0).separation_losses + plant.result(1).separation_losses, 0) << "step " << step;
  }
  // 3.25 NM at about 80 m/s ground speed: about 75 s, the eighth 10 s step.
  ASSERT_GT(released_at, 3);
  EXPECT_LT(released_at, 12);
  EXPECT_EQ(plant.result(1).entry_step, released_at);
  EXPECT_EQ(plant.result(1).release_delay_steps, released_at);
  const SimResult r = plant.finish(released_at + 1);
  EXPECT_EQ(r.separation_losses, 0);
}

TEST(PlantRelease, AClearDepartureLeavesOnTime) {
  TwoAircraft t = overflown_departure();
  t.scenario.aircraft[0].initial.z_m += 1000.0f;  // the arrival 1,100 m above: vertically clear
  PlantSettings ps;
  ps.wind.kind = WindKind::None;
  Plant plant(t.airport, t.scenario, t.model, {a320_performance()}, ps);
  ASSERT_TRUE(plant.begin_step(0));
  EXPECT_EQ(plant.result(1).outcome, Outcome::Flying);
  EXPECT_EQ(plant.result(1).release_delay_steps, 0);
}

}  // namespace
}  // namespace tma
