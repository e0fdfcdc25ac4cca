// Unary envelope, cylinder separation and the landing envelope on crafted cases.
#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.hpp"
#include "core/flight_envelope.hpp"
#include "core/landing_envelope.hpp"
#include "core/separation.hpp"
#include "core/smc_kernels.hpp"

namespace tma {
namespace {

AircraftState at(real x, real y, real z, real tas = 120, real chi = 0, real mass = 60000) {
  AircraftState s;
  s.x_m = x, s.y_m = y, s.z_m = z, s.tas_mps = tas, s.chi_rad = chi, s.mass_kg = mass;
  return s;
}

TEST(Envelope, StateLimits) {
  const EnvelopeLimits e;
  EXPECT_EQ(check_state_envelope(e, at(0, 0, 3000, 120), 42600), 0u);
  EXPECT_EQ(check_state_envelope(e, at(0, 0, 100, 120), 42600), unsigned{kViolAltitude});
  EXPECT_EQ(check_state_envelope(e, at(0, 0, 12500, 170), 42600), unsigned{kViolAltitude});
  EXPECT_EQ(check_state_envelope(e, at(0, 0, 3000, 60), 42600), unsigned{kViolSpeed});
  // 250 kt below 10,000 ft (a setting): 140 m/s is too fast at 2,000 m, fine at 4,000 m.
  EXPECT_EQ(check_state_envelope(e, at(0, 0, 2000, 140), 42600), unsigned{kViolSpeed});
  EXPECT_EQ(check_state_envelope(e, at(0, 0, 4000, 140), 42600), 0u);
  EnvelopeLimits no_rule = e;
  no_rule.low_altitude_speed_limit = false;
  EXPECT_EQ(check_state_envelope(no_rule, at(0, 0, 2000, 140), 42600), 0u);
  EXPECT_EQ(check_state_envelope(e, at(0, 0, 3000, 120, 0, 42000), 42600), unsigned{kViolMass});
  EXPECT_EQ(check_state_envelope(e, at(0, 0, NAN, 120), 42600) & kViolAltitude, unsigned{kViolAltitude});
}

TEST(Envelope, AnAircraftThatStartsOverItsSpeedLimitMayHoldItsSpeedButNotGainMore) {
  // Otherwise every plan of it fails at its first step and the fallback has nothing to rank.
  const EnvelopeLimits e;
  AircraftTask fast;
  fast.initial = at(0, 0, 2000, 140);
  const EnvelopeLimits fe = task_state_envelope(e, fast);
  EXPECT_EQ(check_state_envelope(fe, at(0, 0, 2000, 135), 42600), 0u);
  EXPECT_EQ(check_state_envelope(fe, at(0, 0, 2000, 140), 42600), 0u);
  EXPECT_EQ(check_state_envelope(fe, at(0, 0, 2000, 141), 42600), unsigned{kViolSpeed});
  // Within its limit, the task's state limits are the envelope's.
  AircraftTask legal;
  legal.initial = at(0, 0, 2000, 120);
  EXPECT_EQ(check_state_envelope(task_state_envelope(e, legal), at(0, 0, 2000, 140), 42600), unsigned{kViolSpeed});
}

TEST(Envelope, ControlLimits) {
  const EnvelopeLimits e;
  EXPECT_EQ(check_control_envelope(e, Control{0.5f, 0.1f, 0.05f}), 0u);
  EXPECT_EQ(check_control_envelope(e, Control{1.1f, 0, 0}), unsigned{kViolControl});
  EXPECT_EQ(check_control_envelope(e, Control{0.5f, 30 * kDegToRad, 0}), unsigned{kViolControl});
  EXPECT_EQ(check_control_envelope(e, Control{0.5f, 0, -7 * kDegToRad}), unsigned{kViolControl});
}

// Speed brakes are a throttle below 0 (Control): only arrivals, and only where the profile
// allows them; the report's formulation keeps every throttle in [0, 1].
TEST(Envelope, OnlyArrivalsMayPlanWithTheSpeedBrakesAndOnlyWhereAllowed) {
  EnvelopeLimits e;
  EXPECT_EQ(phase_envelope(e, Role::Arrival).throttle_min, 0.0f);
  EXPECT_EQ(check_control_envelope(phase_envelope(e, Role::Arrival), Control{-0.1f, 0, 0}), unsigned{kViolControl});
  e.arrival_speed_brake_max = 0.8f;
  const EnvelopeLimits arrival = phase_envelope(e, Role::Arrival);
  const EnvelopeLimits departure = phase_envelope(e, Role::Departure);
  EXPECT_EQ(check_control_envelope(arrival, Control{-0.8f, 0, 0}), 0u);
  EXPECT_EQ(check_control_envelope(arrival, Control{-0.9f, 0, 0}), unsigned{kViolControl});
  EXPECT_EQ(check_control_envelope(departure, Control{-0.1f, 0, 0}), unsigned{kViolControl});
  // The optimiser's draws stay inside: uniform ones span the arrival's whole range.
  RngStream rng(7, RngPurpose::InitialControls, 0, 0, 0, 0);
  real lowest = 1.0f;
  for (int i = 0; i < 2000; ++i) {
    const Control a = uniform_control(arrival, rng);
    const Control d = uniform_control(departure, rng);
    ASSERT_GE(a.throttle, -0.8f);
    ASSERT_LE(a.throttle, 1.0f);
    ASSERT_GE(d.throttle, 0.0f);
    ASSERT_GE(perturb_control(departure, PerturbationSigma{0.5f, 0, 0}, Control{0.0f, 0, 0}, rng).throttle, 0.0f);
    ASSERT_GE(perturb_control(arrival, PerturbationSigma{0.5f, 0, 0}, Control{-0.8f, 0, 0}, rng).throttle, -0.8f);
    lowest = std::fmin(lowest, a.throttle);
  }
  EXPECT_LT(lowest, -0.7f);
}

TEST(Separation, CylinderIsHorizontalOrVertical) {
  const SeparationMinima m;  // 3 NM, 1,000 ft
  EXPECT_TRUE(separated(m, at(0, 0, 1000), at(5600, 0, 1000)));
  EXPECT_FALSE(separated(m, at(0, 0, 1000), at(5500, 0, 1000)));
  EXPECT_TRUE(separated(m, at(0, 0, 1000), at(100, 0, 1310)));   // 1,017 ft apart
  EXPECT_FALSE(separated(m, at(0, 0, 1000), at(100, 0, 1300)));  // 984 ft apart
  EXPECT_FALSE(separated(m, at(0, 0, 1000), at(3000, 3000, 1200)));  // 4.2 km, 656 ft
  SeparationMinima tight{2 * kNmToM, 500 * kFtToM};
  EXPECT_TRUE(separated(tight, at(0, 0, 1000), at(3000, 3000, 1200)));
}

// The landing envelope (SPEC E6) in a rotated runway frame: Gatwick's 26L.
class LandingEnvelopeTest : public ::testing::Test {
 protected:
  RunwayFrame f = make_runway_frame(1621.7f, 355.4f, compass_deg_to_chi(257.64f));
  LandingEnvelope env;
  /// A state at (xr, yr) in the runway frame at glide angle beta, heading off by dchi.
  AircraftState on_final(real xr, real yr, real beta_deg, real tas, real dchi_deg) const {
    const real x = f.threshold_x_m + xr * f.cos_axis - yr * f.sin_axis;
    const real y = f.threshold_y_m + xr * f.sin_axis + yr * f.cos_axis;
    const real s = flow_distance_to_go_m({xr, yr}, 15000.0f);
    return at(x, y, s * std::tan(beta_deg * kDegToRad), tas, wrap_pi(f.axis_chi_rad + kPi + dchi_deg * kDegToRad));
  }
};

TEST_F(LandingEnvelopeTest, InsideOnlyWhenAllFiveConditionsHold) {
  EXPECT_TRUE(in_landing_envelope(env, f, 15000.0f, on_final(6000, 300, 3.0f, 85, 2)));
  EXPECT_FALSE(in_landing_envelope(env, f, 15000.0f, on_final(11000, 0, 3.0f, 85, 0)));   // too far
  EXPECT_FALSE(in_landing_envelope(env, f, 15000.0f, on_final(6000, 1500, 3.0f, 85, 0)));  // outside the cone
  EXPECT_FALSE(in_landing_envelope(env, f, 15000.0f, on_final(6000, 0, 4.5f, 85, 0)));     // too high
  EXPECT_FALSE(in_landing_envelope(env, f, 15000.0f, on_final(6000, 0, 1.5f, 85, 0)));     // too low
  EXPECT_FALSE(in_landing_envelope(env, f, 15000.0f, on_final(6000, 0, 3.0f, 85, 15)));    // heading off
  EXPECT_FALSE(in_landing_envelope(env, f, 15000.0f, on_final(6000, 0, 3.0f, 95, 0)));     // too fast
  // The mirror sector behind the runway is excluded (atan2, SPEC E6).
  EXPECT_FALSE(in_landing_envelope(env, f, 15000.0f, on_final(-6000, 0, 3.0f, 85, 180)));
}

}  // namespace
}  // namespace tma
