// The reference approach profile (costs/approach_profile.hpp): the glide path inside the
// gate, a level deceleration segment long enough for the type's drag, the glide path
// beyond; its time to the gate in closed form against a numerical integral; the progress
// term; and the smoothness term.
#include <gtest/gtest.h>

#include <cmath>

#include "core/costs/approach_profile.hpp"
#include "core/costs/smoothness.hpp"
#include "core/performance.hpp"
#include "core/smc_problem.hpp"

namespace tma {
namespace {

ApproachProfile a320_profile(real tas_mps) {
  ModelSettings m;
  AircraftState now;
  now.z_m = 1500;
  now.tas_mps = tas_mps;
  now.mass_kg = 62500;
  return approach_profile_for(a320_performance(), m, now);
}

TEST(ApproachProfile, GlideLevelGlide) {
  const ApproachProfile p = a320_profile(128.6f);
  EXPECT_NEAR(p.gate_z_m, std::tan(3.0f * kDegToRad) * 10000.0f, 0.5f);
  EXPECT_NEAR(profile_height_m(p, 5000), std::tan(3.0f * kDegToRad) * 5000.0f, 0.5f);
  EXPECT_NEAR(profile_height_m(p, p.gate_m + 0.5f * p.decel_m), p.gate_z_m, 1e-3f);
  EXPECT_NEAR(profile_height_m(p, p.gate_m + p.decel_m + 10000), p.gate_z_m + p.descent_tan * 10000, 0.5f);
  // The idle descent of a clean A320 at 250 kt is shallower than 3 deg: 3 deg would speed it up.
  EXPECT_GT(p.descent_tan, std::tan(1.5f * kDegToRad));
  EXPECT_LT(p.descent_tan, p.glide_tan);
  EXPECT_NEAR(profile_tas_mps(p, p.gate_m + p.decel_m + 1000), 128.6f, 1e-3f);
  EXPECT_NEAR(profile_tas_mps(p, 3000), p.gate_tas_mps, 1e-3f);
}

TEST(ApproachProfile, TheLevelSegmentIsWhatTheDragNeeds) {
  // An A320 at idle, level, slows from 250 kt to 85 m/s in some kilometres: more than a
  // standard 3 deg descent gives it, less than the TMA.
  const ApproachProfile p = a320_profile(128.6f);
  EXPECT_GT(p.decel_m, 3000.0f);
  EXPECT_LT(p.decel_m, 25000.0f);
  // From a lower speed, a shorter distance; from under the gate speed, none.
  const ModelSettings m;
  const real z = p.gate_z_m;
  const real from_250kt = idle_level_decel_distance_m(a320_performance(), m, z, 128.6f, 85.0f, 62500);
  EXPECT_NEAR(p.decel_m, m.profile.decel_margin * from_250kt, 1.0f);
  EXPECT_LT(idle_level_decel_distance_m(a320_performance(), m, z, 110.0f, 85.0f, 62500), from_250kt);
  EXPECT_EQ(idle_level_decel_distance_m(a320_performance(), m, z, 80.0f, 85.0f, 62500), 0.0f);
}

TEST(ApproachProfile, BeyondTheLevelSegmentItDescendsAtTheSetShareOfTheIdleAngle) {
  // At the full idle angle an arrival at 250 kt has no way to win back height it fell
  // behind by: a shallower profile leaves it that (ReferenceProfileSettings).
  ModelSettings m;
  AircraftState now;
  now.mass_kg = 62500;
  const ApproachProfile idle = approach_profile_for(a320_performance(), m, now);
  m.profile.descent_fraction = 0.85f;
  const ApproachProfile shallower = approach_profile_for(a320_performance(), m, now);
  EXPECT_NEAR(std::sin(std::atan(shallower.descent_tan)), 0.85f * std::sin(std::atan(idle.descent_tan)), 1e-5f);
  EXPECT_EQ(shallower.decel_m, idle.decel_m);
  EXPECT_LT(profile_height_m(shallower, 50000), profile_height_m(idle, 50000));
}

TEST(ApproachProfile, FarOutTheHeightErrorIsSeenFromTheSetDistance) {
  // 300 m above the profile 60 km out is 0.3 deg from the threshold, next to nothing
  // against a 3 deg scale; seen from 15 km it is 1.1 deg, and scored so.
  const ApproachProfile p = a320_profile(128.6f);
  const real scale = 3.0f * kDegToRad;
  const real s = 60000.0f;
  const real z = profile_height_m(p, s) + 300.0f;
  const real from_threshold = profile_height_score(p, s, z, scale, 0.0f);
  const real from_15km = profile_height_score(p, s, z, scale, 15000.0f);
  EXPECT_GT(from_threshold, 0.9f);
  EXPECT_NEAR(from_15km, 1.0f - std::atan(300.0f / 15000.0f) / scale, 0.02f);
  // Inside the set distance, nothing changes.
  EXPECT_EQ(profile_height_score(p, 12000.0f, 800.0f, scale, 15000.0f), profile_height_score(p, 12000.0f, 800.0f, scale, 0.0f));
}

TEST(ApproachProfile, IsTheTypesNotTheMoments) {
  // Drawn from the speed flown now, the profile ran away: faster, a longer level segment, a
  // lower profile, a steeper idle descent, faster still.
  EXPECT_EQ(a320_profile(110.0f).decel_m, a320_profile(138.0f).decel_m);
  EXPECT_EQ(profile_height_m(a320_profile(110.0f), 25000), profile_height_m(a320_profile(138.0f), 25000));
}

TEST(ApproachProfile, TimeToGateMatchesTheIntegralOfTheSpeed) {
  const ApproachProfile p = a320_profile(128.6f);
  for (real s : {5000.0f, 12000.0f, p.gate_m + p.decel_m, 30000.0f}) {
    double t = 0;
    constexpr double kDs = 1.0;
    for (double u = p.gate_m; u < s; u += kDs) t += kDs / profile_tas_mps(p, static_cast<real>(u + 0.5 * kDs));
    EXPECT_NEAR(profile_time_to_gate_s(p, s), t, 0.2 + 1e-3 * t) << s;
  }
  // Straight in from 30 km at 250 kt and down to 85 m/s: a few minutes.
  EXPECT_GT(profile_time_to_gate_s(p, 30000), 150.0f);
  EXPECT_LT(profile_time_to_gate_s(p, 30000), 300.0f);
}

TEST(ApproachProfile, ProgressScoresTheProfileTimeUsed) {
  const ApproachProfile p = a320_profile(128.6f);
  const real s0 = 30000, h = 60;
  EXPECT_NEAR(progress_score(p, s0, s0 - 60 * 128.6f, h), 1.0f, 1e-3f);  // flown at the profile speed
  EXPECT_NEAR(progress_score(p, s0, s0 - 30 * 128.6f, h), 0.5f, 1e-3f);
  EXPECT_EQ(progress_score(p, s0, s0 + 1000, h), 0.0f);                  // turned away
  EXPECT_EQ(progress_score(p, s0, -1.0f, h), 1.0f);                       // landed
}

TEST(Smoothness, ScoresTheChangeAgainstItsScales) {
  const SmoothnessScales s;
  const Control a{0.5f, 0.0f, 0.0f};
  EXPECT_EQ(control_change_score(s, a, a), 1.0f);
  Control b = a;
  b.climb_rad = s.climb_rad;  // one whole scale in one of three: 1 - 1/3
  EXPECT_NEAR(control_change_score(s, a, b), 2.0f / 3.0f, 1e-6f);
  b.bank_rad = s.bank_rad;
  b.throttle = 0.5f + s.throttle;
  EXPECT_EQ(control_change_score(s, a, b), 0.0f);
}

} // namespace
} // namespace tma
