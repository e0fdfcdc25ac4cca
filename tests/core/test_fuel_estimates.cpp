// Fuel estimates 1, 2 and 3 (src/core/fuel_estimate_*.hpp) on synthetic tracks whose answer
// is known: straight and level at constant speed with and without a constant wind, a steady
// climb, a track flown by the model itself, and the report's rule that no step burns
// negative fuel. The expected burns are computed here from the model's own building blocks
// (drag_n, thrust_limits, fuel_flow_kgps) step by step, not through the estimates' code.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/atmosphere.hpp"
#include "core/dynamics.hpp"
#include "core/fuel_estimate_1.hpp"
#include "core/fuel_estimate_2.hpp"
#include "core/fuel_estimate_3.hpp"
#include "core/local_linear_smoother.hpp"
#include "core/pchip.hpp"
#include "core/performance.hpp"

namespace tma {
namespace {

constexpr real kMass = 62000;

/// A track along heading chi at constant TAS, climb angle gamma and wind w, every dt_s.
std::vector<RecordedSample> straight_track(real tas, real chi, real gamma, Wind w, real z0, double dt_s, int n) {
  std::vector<RecordedSample> t;
  for (int k = 0; k < n; ++k) {
    const double time = k * dt_s;
    RecordedSample s;
    s.time_s = time;
    s.state.x_m = static_cast<real>(time * (tas * std::cos(chi) * std::cos(gamma) + w.u_mps));
    s.state.y_m = static_cast<real>(time * (tas * std::sin(chi) * std::cos(gamma) + w.v_mps));
    s.state.z_m = z0 + static_cast<real>(time * tas * std::sin(gamma));
    s.state.tas_mps = tas;
    s.state.chi_rad = chi;
    t.push_back(s);
  }
  return t;
}

/// The burn of a track flown at constant TAS and climb angle, with no turn: per step the
/// required thrust is D + m g sin(gamma) at the running mass, within the limits.
double expected_burn_kg(const PerformanceParams& p, const std::vector<RecordedSample>& t, real gamma, real mass) {
  double burn = 0;
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    const AircraftState& s = t[k].state;
    const real dt = static_cast<real>(t[k + 1].time_s - t[k].time_s);
    const real thrust = drag_n(p, AeroConfig::Clean, mass, s.tas_mps, s.z_m, gamma, 0.0f) + mass * kG0 * std::sin(gamma);
    const ThrustLimits lim = thrust_limits(p, s.tas_mps, s.z_m);
    EXPECT_GT(thrust, lim.idle_n);
    EXPECT_LT(thrust, lim.max_n);
    const real fuel = dt * fuel_flow_kgps(p, thrust);
    burn += fuel;
    mass -= fuel;
  }
  return burn;
}

TEST(FuelEstimates, StraightLevelStillAirBothEstimatesGiveTheCruiseBurn) {
  const PerformanceParams p = a320_performance();
  const auto track = straight_track(130, 0.4f, 0, {}, 3000, 60, 11);
  const double expected = expected_burn_kg(p, track, 0, kMass);
  const FuelEstimate e1 = fuel_estimate_1(p, track, kMass);
  const FuelEstimate e2 = fuel_estimate_2(p, track, kMass);
  ASSERT_EQ(e1.steps.size(), 10u);
  EXPECT_NEAR(e1.fuel_kg, expected, 1e-4 * expected);
  EXPECT_NEAR(e2.fuel_kg, expected, 2e-3 * expected);  // v^ = d / dt from float positions
  EXPECT_NEAR(e1.final_mass_kg, kMass - expected, 0.05);
  for (const FuelEstimateStep& s : e1.steps) {
    EXPECT_NEAR(s.wind.u_mps, 0, 1e-2);
    EXPECT_NEAR(s.wind.v_mps, 0, 1e-2);
    EXPECT_NEAR(s.control.bank_rad, 0, 1e-6);
    EXPECT_NEAR(s.control.climb_rad, 0, 1e-6);
    EXPECT_GT(s.control.throttle, 0);
    EXPECT_LT(s.control.throttle, 1);
  }
  EXPECT_EQ(e1.rejected_steps + e1.above_max + e1.below_idle, 0);
  // An A320 at 130 m/s TAS, 3 km, 62 t burns about 0.6-0.9 kg/s: 10 minutes, 350-550 kg.
  EXPECT_GT(expected, 300);
  EXPECT_LT(expected, 600);
}

TEST(FuelEstimates, Estimate1RecoversAConstantWindAndIgnoresIt) {
  const PerformanceParams p = a320_performance();
  const Wind w{12.0f, -7.0f};
  const auto calm = straight_track(130, 0.4f, 0, {}, 3000, 60, 11);
  const auto windy = straight_track(130, 0.4f, 0, w, 3000, 60, 11);
  const FuelEstimate e1 = fuel_estimate_1(p, windy, kMass);
  ASSERT_EQ(e1.steps.size(), 10u);
  for (const FuelEstimateStep& s : e1.steps) {
    EXPECT_NEAR(s.wind.u_mps, w.u_mps, 2e-2);
    EXPECT_NEAR(s.wind.v_mps, w.v_mps, 2e-2);
  }
  EXPECT_NEAR(e1.fuel_kg, fuel_estimate_1(p, calm, kMass).fuel_kg, 1e-3);
  // Estimate 2 assumes still air: the ground speed is its airspeed, so a tailwind component
  // (here +9 m/s along the heading) makes it overshoot v and ask for less thrust.
  const FuelEstimate e2 = fuel_estimate_2(p, windy, kMass);
  EXPECT_LT(e2.fuel_kg, 0.9 * e1.fuel_kg);
  for (const FuelEstimateStep& s : e2.steps) EXPECT_EQ(s.wind.u_mps, 0);
}

TEST(FuelEstimates, SteadyClimbGivesClimbAngleAndClimbBurn) {
  const PerformanceParams p = a320_performance();
  const real gamma = 3.0f * kDegToRad;
  const auto track = straight_track(110, -2.0f, gamma, {}, 500, 20, 16);
  const double expected = expected_burn_kg(p, track, gamma, kMass);
  const FuelEstimate e1 = fuel_estimate_1(p, track, kMass);
  const FuelEstimate e2 = fuel_estimate_2(p, track, kMass);
  const FuelEstimate e3 = fuel_estimate_3(p, track, kMass);
  for (const FuelEstimateStep& s : e1.steps) EXPECT_NEAR(s.control.climb_rad, gamma, 1e-4);
  EXPECT_NEAR(e1.fuel_kg, expected, 2e-4 * expected);
  EXPECT_NEAR(e2.fuel_kg, expected, 2e-3 * expected);
  // Estimate 3 flies the same straight line at 2 s: the drag at the current height instead of
  // the interval's first sample, a few 1e-4 of the burn.
  EXPECT_NEAR(e3.fuel_kg, expected, 2e-3 * expected);
}

TEST(FuelEstimates, Estimate1RecoversTheControlsAndWindOfAModelFlight) {
  // Fly the model itself, then give estimate 1 only x, y, z, v, chi and m(1).
  const PerformanceParams p = a320_performance();
  AircraftState s{0, 0, 2500, 125, 1.0f, kMass};
  const Wind w{-6.0f, 4.0f};
  std::vector<RecordedSample> track;
  std::vector<Control> flown;
  double burn = 0;
  for (int k = 0; k < 30; ++k) {
    track.push_back({k * 10.0, s, AeroConfig::Clean});
    const Control c{0.35f + 0.01f * (k % 7), (k < 15 ? 15.0f : -10.0f) * kDegToRad, (k % 10 - 5) * 0.4f * kDegToRad};
    const StepResult r = step_dynamics(p, AeroConfig::Clean, s, c, w, 10.0f);
    flown.push_back(c);
    burn += r.fuel_kg;
    s = r.next;
  }
  track.push_back({300.0, s, AeroConfig::Clean});
  const FuelEstimate e1 = fuel_estimate_1(p, track, kMass);
  ASSERT_EQ(e1.steps.size(), 30u);
  for (std::size_t k = 0; k < e1.steps.size(); ++k) {
    const FuelEstimateStep& e = e1.steps[k];
    EXPECT_NEAR(e.control.throttle, flown[k].throttle, 2e-3) << k;
    EXPECT_NEAR(e.control.bank_rad, flown[k].bank_rad, 1e-3) << k;
    EXPECT_NEAR(e.control.climb_rad, flown[k].climb_rad, 1e-4) << k;
    EXPECT_NEAR(e.wind.u_mps, w.u_mps, 2e-2) << k;
    EXPECT_NEAR(e.wind.v_mps, w.v_mps, 2e-2) << k;
    // The model flown from the solved controls lands on the next recorded sample.
    const AircraftState& next = track[k + 1].state;
    EXPECT_NEAR(e.predicted.x_m, next.x_m, 0.2) << k;
    EXPECT_NEAR(e.predicted.z_m, next.z_m, 0.05) << k;
    EXPECT_NEAR(e.predicted.tas_mps, next.tas_mps, 0.01) << k;
    EXPECT_NEAR(e.predicted.chi_rad, next.chi_rad, 1e-4) << k;
  }
  EXPECT_NEAR(e1.fuel_kg, burn, 1e-3 * burn);
  // Estimate 3 sees the same flight joined by smooth curves: close, not exact (the model's
  // controls jump at each sample, the curves do not).
  const FuelEstimate e3 = fuel_estimate_3(p, track, kMass);
  EXPECT_NEAR(e3.fuel_kg, burn, 0.05 * burn);
}

TEST(FuelEstimates, NoStepBurnsNegativeFuelOrGainsMass) {
  // A hard deceleration in a steep descent: the required thrust is far below zero.
  const PerformanceParams p = a320_performance();
  std::vector<RecordedSample> track;
  real x = 0;
  for (int k = 0; k < 8; ++k) {
    RecordedSample s;
    s.time_s = 60.0 * k;
    s.state = {x, 0, 6000.0f - 700.0f * k, 170.0f - 12.0f * k, 0, 0};
    x += 60.0f * (s.state.tas_mps - 6.0f);  // the mean speed over the step, so v^ ~ v too
    track.push_back(s);
  }
  for (bool clip : {true, false}) {
    FuelEstimateSettings set;
    set.clip_thrust_to_limits = clip;
    for (const FuelEstimate& e : {fuel_estimate_1(p, track, kMass, set), fuel_estimate_2(p, track, kMass, set),
                                  fuel_estimate_3(p, track, kMass, {set, 2.0, 0.0})}) {
      real mass = kMass;
      EXPECT_GT(e.below_idle, 0);
      for (const FuelEstimateStep& s : e.steps) {
        EXPECT_GE(s.fuel_kg, 0);
        EXPECT_LE(s.mass_kg, mass);
        mass = s.mass_kg;
        EXPECT_LT(s.required_thrust_n, 0);
        if (!clip) {
          EXPECT_NEAR(s.thrust_n, s.required_thrust_n, 1e-4f * std::fabs(s.required_thrust_n));
        }
      }
      EXPECT_GE(e.fuel_kg, 0);
    }
  }
}

TEST(FuelEstimates, Estimate2OverestimatesACircle) {
  // The report's known weakness: a 60 s orbit returns near its start, so d / dt is far below
  // the true airspeed and the thrust to regain v is over-estimated.
  const PerformanceParams p = a320_performance();
  std::vector<RecordedSample> track;
  const real v = 110, rate = kTwoPi / 62.0f, radius = v / rate;  // just under one turn a minute
  for (int k = 0; k < 6; ++k) {
    const real a = rate * 60.0f * k;
    RecordedSample s;
    s.time_s = 60.0 * k;
    s.state = {radius * std::sin(a), radius * (1 - std::cos(a)), 2000, v, wrap_pi(a), 0};
    track.push_back(s);
  }
  const FuelEstimate e1 = fuel_estimate_1(p, track, kMass);
  const FuelEstimate e2 = fuel_estimate_2(p, track, kMass);
  EXPECT_GT(e2.fuel_kg, 2.0 * e1.fuel_kg);
  EXPECT_GT(e2.above_max, 0);
}

TEST(FuelEstimates, GapsAndBadSamplesAreCountedAndBurnNothing) {
  const PerformanceParams p = a320_performance();
  auto track = straight_track(130, 0.4f, 0, {}, 3000, 60, 6);
  track[3].time_s += 1000;  // a 1060 s gap before sample 3 ...
  for (std::size_t k = 4; k < track.size(); ++k) track[k].time_s += 1000;
  track[5].state.z_m = std::numeric_limits<real>::quiet_NaN();  // ... and a bad last sample
  const FuelEstimate e1 = fuel_estimate_1(p, track, kMass);
  EXPECT_EQ(e1.steps.size(), 3u);  // 0-1, 1-2, 3-4
  EXPECT_EQ(e1.rejected_steps, 2);
  EXPECT_TRUE(std::isfinite(e1.fuel_kg));
  const FuelEstimate e3 = fuel_estimate_3(p, track, kMass);
  EXPECT_EQ(e3.rejected_steps, 2);
  EXPECT_NEAR(e3.fuel_kg, e1.fuel_kg, 2e-3 * e1.fuel_kg);
}

TEST(FuelEstimates, CurvesAndSmootherKeepLinesAndDoNotOvershoot) {
  const std::vector<double> t{0, 10, 25, 30, 60};
  const std::vector<double> line{1, 3, 6, 7, 13};  // 1 + 0.2 t
  EXPECT_EQ(smooth_local_linear(t, line, 0), line);
  const std::vector<double> smooth = smooth_local_linear(t, line, 30);
  for (std::size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(smooth[k], line[k], 1e-9);
  const std::vector<double> m = pchip_slopes(t, line);
  for (double s : m) EXPECT_NEAR(s, 0.2, 1e-9);
  // A level-off: the curve stays within the samples' values.
  const std::vector<double> step{0, 0, 100, 100, 100};
  const std::vector<double> ms = pchip_slopes(t, step);
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    for (double u = t[k]; u <= t[k + 1]; u += 0.5) {
      const double v = pchip_value(t, step, ms, k, u);
      EXPECT_GE(v, -1e-9);
      EXPECT_LE(v, 100 + 1e-9);
    }
  }
}

TEST(Atmosphere, CasToTasInvertsTasToCas) {
  for (real h : {0.0f, 3000.0f, 11000.0f}) {
    for (real tas : {80.0f, 150.0f, 240.0f}) EXPECT_NEAR(cas_to_tas(tas_to_cas(tas, h), h), tas, 0.05f);
  }
}

} // namespace
} // namespace tma
