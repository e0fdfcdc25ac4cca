// One step of the report's difference equations (eq. hor) against a hand computation, and
// the model's building blocks against published numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "core/atmosphere.hpp"
#include "core/dynamics.hpp"
#include "core/performance.hpp"

namespace tma {
namespace {

TEST(Atmosphere, IsaMatchesStandardTable) {
  EXPECT_NEAR(isa_temperature(0.0f), 288.15f, 1e-3f);
  EXPECT_NEAR(isa_density(0.0f), 1.225f, 1e-4f);
  EXPECT_NEAR(isa_pressure(0.0f), 101325.0f, 5.0f);
  // ISA table: 5,000 m: 255.65 K, 0.7361 kg/m^3, 54,020 Pa; 11,000 m: 216.65 K, 0.3639 kg/m^3.
  EXPECT_NEAR(isa_temperature(5000.0f), 255.65f, 1e-2f);
  EXPECT_NEAR(isa_density(5000.0f), 0.7361f, 2e-3f);
  EXPECT_NEAR(isa_pressure(5000.0f), 54020.0f, 150.0f);
  EXPECT_NEAR(isa_density(11000.0f), 0.3639f, 2e-3f);
  // CAS equals TAS at sea level.
  EXPECT_NEAR(tas_to_cas(100.0f, 0.0f), 100.0f, 0.05f);
}

TEST(Dynamics, OneStepMatchesHandComputation) {
  const PerformanceParams p = a320_performance();
  AircraftState s;
  s.x_m = 1000;
  s.y_m = -2000;
  s.z_m = 3000;
  s.tas_mps = 120;
  s.chi_rad = 0.5f;
  s.mass_kg = 65000;
  const Control c{0.4f, 10.0f * kDegToRad, 2.0f * kDegToRad};
  const Wind w{3.0f, -1.5f};
  const real dt = 10.0f;
  const StepResult r = step_dynamics(p, AeroConfig::Clean, s, c, w, dt);

  // By hand, in double precision, from the same formulas.
  const double g = 9.80665, gam = 2.0 * M_PI / 180.0, phi = 10.0 * M_PI / 180.0;
  const double lim_idle = idle_thrust_n(p, 120, 3000), lim_max = max_thrust_n(p, 120, 3000);
  const double thrust = lim_idle + 0.4 * (lim_max - lim_idle);
  const double rho = isa_density(3000.0f);
  const double qs = 0.5 * rho * 120.0 * 120.0 * 124.0;
  const double cl = 65000.0 * g * std::cos(gam) / std::cos(phi) / qs;
  const double drag = (0.018 + 0.039 * cl * cl) * qs;
  EXPECT_NEAR(r.next.x_m, 1000 + dt * (120 * std::cos(0.5) * std::cos(gam) + 3.0), 0.05);
  EXPECT_NEAR(r.next.y_m, -2000 + dt * (120 * std::sin(0.5) * std::cos(gam) - 1.5), 0.05);
  EXPECT_NEAR(r.next.z_m, 3000 + dt * 120 * std::sin(gam), 0.01);
  EXPECT_NEAR(r.next.tas_mps, 120 + dt * ((thrust - drag) / 65000.0 - g * std::sin(gam)), 0.01);
  EXPECT_NEAR(r.next.chi_rad, 0.5 + dt * g * std::tan(phi) * std::cos(gam) / 120.0, 1e-5);
  EXPECT_NEAR(r.thrust_n, thrust, 1.0);
  EXPECT_GT(r.fuel_kg, 0.0f);
  EXPECT_NEAR(r.next.mass_kg, 65000.0 - r.fuel_kg, 0.01);
  // Positive bank turns left (SPEC C3): heading grows.
  EXPECT_GT(r.next.chi_rad, s.chi_rad);
}

TEST(Dynamics, ThrustLimitsAreOrderedAndFallWithAltitude) {
  const PerformanceParams p = a320_performance();
  const ThrustLimits low = thrust_limits(p, 100.0f, 500.0f);
  const ThrustLimits high = thrust_limits(p, 200.0f, 10000.0f);
  EXPECT_GT(low.max_n, low.idle_n);
  EXPECT_GT(high.max_n, high.idle_n);
  EXPECT_GT(low.max_n, high.max_n);
  // OpenAP's climb thrust at 500 m, 100 m/s, zero rate of climb: 110.9 kN, computed by hand
  // from thrust.py's segment-1 formula (below the 235.8 kN static take-off thrust).
  EXPECT_NEAR(low.max_n, 110896.0f, 150.0f);
  EXPECT_LT(low.max_n, takeoff_thrust_n(p, 100.0f, 500.0f));
  // Idle is 7 % of take-off thrust (data README).
  EXPECT_NEAR(low.idle_n, 0.07f * takeoff_thrust_n(p, 100.0f, 500.0f), 1.0f);
}

TEST(Dynamics, ApproachConfigurationOnlyForSlowArrivalsNearTheThreshold) {
  const ApproachConfigSettings a;
  const RunwayFrame rw = make_runway_frame(0, 0, kPi);
  AircraftState s;
  s.x_m = 15000;
  s.z_m = 800;
  s.tas_mps = 95;
  EXPECT_EQ(aero_config_for(a, Role::Arrival, rw, s), AeroConfig::Approach);
  s.z_m = 500;
  EXPECT_EQ(aero_config_for(a, Role::Arrival, rw, s), AeroConfig::ApproachGearDown);
  EXPECT_EQ(aero_config_for(a, Role::Departure, rw, s), AeroConfig::Clean);
  s.tas_mps = 110;
  EXPECT_EQ(aero_config_for(a, Role::Arrival, rw, s), AeroConfig::Clean);
  s.tas_mps = 95;
  s.x_m = 25000;
  EXPECT_EQ(aero_config_for(a, Role::Arrival, rw, s), AeroConfig::Clean);
}

// The speed brakes (a throttle below 0): the idle descent that holds the speed steepens
// from the clean 2.1 deg of an A320 at 250 kt to about 4.1 deg fully out (its descent rate
// about doubles), the fuel flow stays idle's, and half out gives half the extra drag.
TEST(Dynamics, SpeedBrakesSteepenTheIdleDescent) {
  const PerformanceParams p = a320_performance();
  AircraftState s;
  s.z_m = 1500;
  s.tas_mps = 128.6f;
  s.mass_kg = 64000;
  const auto descent_deg = [&](real throttle) {
    return std::asin(-level_acceleration_mps2(p, AeroConfig::Clean, s, throttle) / kG0) * kRadToDeg;
  };
  EXPECT_NEAR(descent_deg(0.0f), 2.1, 0.25);
  EXPECT_NEAR(descent_deg(-1.0f), 4.1, 0.3);
  EXPECT_NEAR(descent_deg(-0.5f) - descent_deg(0.0f), 0.5 * (descent_deg(-1.0f) - descent_deg(0.0f)), 0.02);
  const Control idle{0.0f, 0, -3 * kDegToRad}, braked{-1.0f, 0, -3 * kDegToRad};
  const AirStep a = step_air(p, AeroConfig::Clean, s, idle, control_trig(idle), 10.0f);
  const AirStep b = step_air(p, AeroConfig::Clean, s, braked, control_trig(braked), 10.0f);
  EXPECT_FLOAT_EQ(b.fuel_kg, a.fuel_kg);
  EXPECT_FLOAT_EQ(b.thrust_n, a.thrust_n);
  EXPECT_FLOAT_EQ(b.z_m, a.z_m);
  EXPECT_LT(b.tas_mps, a.tas_mps - 1.0f);
  // Beyond full travel the brakes give no more.
  const Control past{-3.0f, 0, -3 * kDegToRad};
  EXPECT_FLOAT_EQ(step_air(p, AeroConfig::Clean, s, past, control_trig(past), 10.0f).tas_mps, b.tas_mps);
}

}  // namespace
}  // namespace tma
