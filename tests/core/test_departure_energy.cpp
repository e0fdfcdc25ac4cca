// The departure fuel term net of energy (costs/departure_energy.hpp): energy beyond the
// targets earns nothing; the credit of a full-thrust climb never exceeds its burn; and a
// departure that climbs at full thrust scores a better fuel term than one that flies level
// at part thrust, where SPEC E3's plain burn scores it worse (why departures flew level).
#include <gtest/gtest.h>

#include <cmath>

#include "core/costs/departure_energy.hpp"
#include "core/costs/fuel.hpp"
#include "core/dynamics.hpp"
#include "core/fuel_flow.hpp"
#include "core/performance.hpp"
#include "core/thrust.hpp"

namespace tma {
namespace {

constexpr real kDt = 10.0f;
constexpr int kSteps = 6;

struct Flown {
  AircraftState end;
  real burn_kg = 0;
};

Flown fly(const PerformanceParams& p, AircraftState s, const Control& c) {
  Flown f;
  for (int k = 0; k < kSteps; ++k) {
    const StepResult r = step_dynamics(p, AeroConfig::Clean, s, c, Wind{}, kDt);
    f.burn_kg += r.fuel_kg;
    s = r.next;
  }
  f.end = s;
  return f;
}

AircraftState departure_at(real z_m, real tas_mps, real mass_kg) {
  AircraftState s;
  s.z_m = z_m;
  s.tas_mps = tas_mps;
  s.mass_kg = mass_kg;
  return s;
}

real fuel_per_energy(const PerformanceParams& p, const AircraftState& s) {
  const ThrustLimits lim = thrust_limits(p, s.tas_mps, s.z_m);
  return s.mass_kg * 9.80665f * fuel_flow_kgps(p, lim.max_n) / (lim.max_n * s.tas_mps);
}

TEST(DepartureEnergy, EnergyBeyondTheTargetsEarnsNothing) {
  const real at_targets = capped_energy_height_m(3000.0f, 128.0f, 3000.0f, 128.0f);
  EXPECT_EQ(capped_energy_height_m(3500.0f, 150.0f, 3000.0f, 128.0f), at_targets);
  EXPECT_LT(capped_energy_height_m(2900.0f, 128.0f, 3000.0f, 128.0f), at_targets);
  EXPECT_EQ(net_of_energy_burn_kg(50.0f, 1000.0f, 0.0f, 0.1f), 50.0f);  // no step flown: no credit
}

TEST(DepartureEnergy, AFullThrustClimbsCreditNeverExceedsItsBurn) {
  const PerformanceParams p = a320_performance();
  for (real z : {400.0f, 2000.0f, 5000.0f}) {
    const AircraftState s = departure_at(z, 125.0f, p.mtow_kg);
    const real sin_climb = level_acceleration_mps2(p, AeroConfig::Clean, s, 1.0f) / 9.80665f;
    const Flown f = fly(p, s, Control{1.0f, 0.0f, std::asin(sin_climb)});
    const real start = capped_energy_height_m(s.z_m, s.tas_mps, 10000.0f, 128.6f);
    const real end = capped_energy_height_m(f.end.z_m, f.end.tas_mps, 10000.0f, 128.6f);
    ASSERT_GT(end, start + 100.0f) << z;  // it did climb
    const real net = net_of_energy_burn_kg(f.burn_kg, start, end, fuel_per_energy(p, s));
    EXPECT_GT(net, 0.0f) << z;          // the drag-free bound: never more credit than burn
    EXPECT_LT(net, 0.9f * f.burn_kg) << z;  // and a real share of it went into height
  }
}

TEST(DepartureEnergy, ClimbingAtFullThrustScoresBetterThanLevelFlightNetOfEnergy) {
  const PerformanceParams p = a320_performance();
  const AircraftState s = departure_at(1000.0f, 125.0f, p.mtow_kg);
  const ThrustLimits lim = thrust_limits(p, s.tas_mps, s.z_m);
  const real f_max = static_cast<real>(kSteps) * kDt * fuel_flow_kgps(p, lim.max_n);
  const real sin_climb = level_acceleration_mps2(p, AeroConfig::Clean, s, 1.0f) / 9.80665f;
  const Flown climb = fly(p, s, Control{1.0f, 0.0f, std::asin(sin_climb)});
  // Level at the speed it holds: the throttle that balances drag.
  const real a0 = level_acceleration_mps2(p, AeroConfig::Clean, s, 0.0f);
  const real a1 = level_acceleration_mps2(p, AeroConfig::Clean, s, 1.0f);
  const Flown level = fly(p, s, Control{-a0 / (a1 - a0), 0.0f, 0.0f});
  ASSERT_NEAR(level.end.z_m, s.z_m, 1.0f);
  // SPEC E3: the level flight burns less and scores better.
  EXPECT_GT(fuel_score(level.burn_kg, f_max), fuel_score(climb.burn_kg, f_max));
  const real k = fuel_per_energy(p, s);
  const real e0 = capped_energy_height_m(s.z_m, s.tas_mps, 10000.0f, 128.6f);
  auto net = [&](const Flown& f) {
    return net_of_energy_burn_kg(f.burn_kg, e0, capped_energy_height_m(f.end.z_m, f.end.tas_mps, 10000.0f, 128.6f), k);
  };
  EXPECT_GT(fuel_score(net(climb), f_max), fuel_score(net(level), f_max));
}

}  // namespace
}  // namespace tma
