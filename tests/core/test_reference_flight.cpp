// The reference flights (reference_flight.hpp), the yardstick of the plan-quality measures,
// against closed forms: a straight-in arrival on its profile takes the profile's time to the
// gate, its fuel beyond idle fuel flow is the same from any distance, and it does not turn; a departure towards the bearing it faces
// climbs out without turning and leaves the TMA in the time the distance needs at no more
// than its speeds.
#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.hpp"
#include "core/costs/approach_profile.hpp"
#include "core/fuel_flow.hpp"
#include "core/performance.hpp"
#include "core/reference_flight.hpp"
#include "core/runway_frame.hpp"
#include "core/smc_problem.hpp"
#include "core/thrust.hpp"

namespace tma {
namespace {

ModelSettings flyable() {
  ModelSettings m;
  m.flow.kind = FlowKind::Intercept;
  m.flow.join_distance_m = 14000.0f;
  m.flow.turn_radius_m = 3000.0f;
  m.flow.capture_cone_rad = 15.0f * kDegToRad;
  m.profile.enabled = true;
  return m;
}

// The report's TMA: runway 27, its threshold 1.5 km east of the ARP.
RunwayFrame runway_27() { return make_runway_frame(1500.0f, 0.0f, compass_deg_to_chi(270.0f)); }

TEST(ReferenceFlight, StraightInOnTheProfileTakesTheProfilesTime) {
  const ModelSettings m = flyable();
  const PerformanceParams perf = a320_performance();
  AircraftState s;
  s.mass_kg = 62500.0f;
  const ApproachProfile p = approach_profile_for(perf, m, s);
  double above_idle_from_20km_kg = 0.0;
  for (real s0 : {20000.0f, 30000.0f, 45000.0f}) {
    s.x_m = 1500.0f + s0;  // on the axis, s0 out
    s.y_m = 0.0f;
    s.z_m = profile_height_m(p, s0);
    s.tas_mps = profile_tas_mps(p, s0);
    s.chi_rad = compass_deg_to_chi(270.0f);
    const ReferenceFlight r = arrival_reference(perf, m, runway_27(), s);
    ASSERT_TRUE(r.reached) << s0;
    // The profile's time to the gate, in closed form; the envelope opens a little before
    // the gate speed (85 m/s) is reached, so at most that.
    const double t_profile = profile_time_to_gate_s(p, s0);
    EXPECT_LE(r.time_s, 1.02 * t_profile) << s0;
    EXPECT_GE(r.time_s, 0.85 * t_profile) << s0;
    EXPECT_LT(r.turn_deg, 1.0) << s0;
    // Fuel: idle fuel flow (at the average height) over the time, plus what holding the
    // profile's speed on the level segment takes in the approach configuration, which is
    // the same from every start: a longer idle descent costs idle fuel and nothing more.
    const real mid_z = 0.5f * (s.z_m + p.gate_z_m);
    const real idle_ff = fuel_flow_kgps(perf, thrust_limits(perf, 110.0f, mid_z).idle_n);
    const double above_idle_kg = r.fuel_kg - idle_ff * r.time_s;
    EXPECT_GE(above_idle_kg, -2.0) << s0;
    EXPECT_LT(above_idle_kg, 25.0) << s0;
    if (s0 == 20000.0f) above_idle_from_20km_kg = above_idle_kg;
    EXPECT_NEAR(above_idle_kg, above_idle_from_20km_kg, 4.0) << s0;
  }
}

TEST(ReferenceFlight, ADepartureFacingItsBearingClimbsOutWithoutTurning) {
  ModelSettings m = flyable();
  const PerformanceParams perf = a320_performance();
  AircraftState s;
  s.x_m = -1500.0f;  // over the far end of runway 27, on its heading: bearing 270
  s.z_m = 400.0f;
  s.tas_mps = 95.0f;
  s.chi_rad = compass_deg_to_chi(270.0f);
  s.mass_kg = 78000.0f;
  const ReferenceFlight r = departure_reference(perf, m, s, compass_deg_to_chi(270.0f), 10000.0f, 128.6f);
  ASSERT_TRUE(r.reached);
  EXPECT_LT(r.turn_deg, 1.0);
  // 28.5 km to the boundary at 95 to 128.6 m/s.
  const double distance_m = m.tma_radius_m - 1500.0;
  EXPECT_GE(r.time_s, distance_m / 128.6 - 1.0);
  EXPECT_LE(r.time_s, distance_m / 95.0 + 1.0);
  // At climb thrust: at least the fuel flow of idle, at most that of full thrust at sea level.
  EXPECT_GT(r.fuel_kg, fuel_flow_kgps(perf, thrust_limits(perf, 110.0f, 3000.0f).idle_n) * r.time_s);
  EXPECT_LT(r.fuel_kg, fuel_flow_kgps(perf, thrust_limits(perf, 95.0f, 0.0f).max_n) * r.time_s);
}

}  // namespace
}  // namespace tma
