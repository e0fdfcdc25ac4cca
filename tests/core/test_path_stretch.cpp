// Path stretching (path_stretch.hpp): an arrival on its profile keeps the nominal join
// point; one above it has the join point moved out just far enough for the path to lose the
// height; one established on the final approach is never sent back out; and the stretched
// field's lines still enter the landing cone on the runway heading.
#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.hpp"
#include "core/costs/approach_profile.hpp"
#include "core/flow_field.hpp"
#include "core/landing_envelope.hpp"
#include "core/path_stretch.hpp"

namespace tma {
namespace {

FlowFieldSettings stretching() {
  FlowFieldSettings f;
  f.kind = FlowKind::Intercept;
  f.join_distance_m = 14000.0f;
  f.turn_radius_m = 3000.0f;
  f.capture_cone_rad = 15.0f * kDegToRad;
  f.stretch_max_m = 30000.0f;
  return f;
}

// An A320-like profile: 10 km gate, 12 km level segment, 1.8 deg beyond.
ApproachProfile profile() {
  ApproachProfile p;
  p.decel_m = 12000.0f;
  p.descent_tan = std::tan(1.8f * kDegToRad);
  p.stretch_descent_tan = p.descent_tan;  // no speed brakes
  return p;
}

constexpr real kLimitM = 44000.0f;
constexpr real kOutboundRad = 0.0f;  // runway frame: +x, away from the threshold

real distance_with(const FlowFieldSettings& f, RunwayPoint p, real extension_m) {
  FlowFieldSettings moved = f;
  moved.extension_m = extension_m;
  return flow_sample(p, moved).distance_m;
}

TEST(PathStretch, TheProfileDistanceAtAHeightInvertsTheProfile) {
  const ApproachProfile p = profile();
  for (real z : {100.0f, 400.0f, 600.0f, 1500.0f, 3000.0f}) {
    EXPECT_NEAR(profile_height_m(p, profile_distance_at_height_m(p, z)), z, 0.5f) << z;
  }
}

TEST(PathStretch, AnArrivalOnItsProfileKeepsTheNominalJoinPoint) {
  const FlowFieldSettings f = stretching();
  const RunwayPoint beside{0.0f, 8000.0f};
  const real z = profile_height_m(profile(), distance_with(f, beside, 0.0f));
  EXPECT_EQ(join_extension_m(beside, kOutboundRad, z, 128.6f, profile(), f, kLimitM), 0.0f);
}

TEST(PathStretch, AHighArrivalGetsTheShortestStretchThatLosesTheHeight) {
  const FlowFieldSettings f = stretching();
  const ApproachProfile p = profile();
  for (RunwayPoint at : {RunwayPoint{0.0f, 8000.0f}, RunwayPoint{-20000.0f, -15000.0f}, RunwayPoint{10000.0f, 20000.0f}}) {
    const real z = profile_height_m(p, distance_with(f, at, 0.0f)) + 600.0f;
    const real e = join_extension_m(at, kOutboundRad, z, 128.6f, p, f, kLimitM);
    const real needed = shortest_distance_from_height_m(p, z - f.stretch_tolerance_m);
    ASSERT_GT(e, 0.0f) << at.x_m << " " << at.y_m;
    EXPECT_GE(distance_with(f, at, e), needed) << at.x_m << " " << at.y_m;
    EXPECT_LT(distance_with(f, at, e - f.stretch_step_m), needed) << at.x_m << " " << at.y_m;
    // Higher still: a longer stretch, never a shorter one.
    EXPECT_GE(join_extension_m(at, kOutboundRad, z + 300.0f, 128.6f, p, f, kLimitM), e) << at.x_m << " " << at.y_m;
  }
}

// Where the speed brakes may steepen the descent (stretch_descent_tan), the path needs less
// stretching for the same height: a shorter extension, none for a small excess.
TEST(PathStretch, SpeedBrakesShortenTheStretch) {
  const FlowFieldSettings f = stretching();
  const ApproachProfile clean = profile();
  ApproachProfile braked = clean;
  braked.stretch_descent_tan = std::tan(2.7f * kDegToRad);
  const RunwayPoint behind{-20000.0f, -15000.0f};
  const real z = profile_height_m(clean, distance_with(f, behind, 0.0f));
  for (real excess : {300.0f, 900.0f}) {
    const real e_clean = join_extension_m(behind, kOutboundRad, z + excess, 128.6f, clean, f, kLimitM);
    const real e_braked = join_extension_m(behind, kOutboundRad, z + excess, 128.6f, braked, f, kLimitM);
    ASSERT_GT(e_clean, 0.0f) << excess;
    EXPECT_LT(e_braked, e_clean) << excess;
  }
  EXPECT_EQ(join_extension_m(behind, kOutboundRad, z + 300.0f, 128.6f, braked, f, kLimitM), 0.0f);
}

TEST(PathStretch, TheAnswerDoesNotDependOnTheExtensionTheSettingsCarry) {
  // The reference flight hands its settings back with the extension it flew: the answer
  // must be the same (it flipped between the longest stretch and 0 every other time).
  const FlowFieldSettings f = stretching();
  for (real z : {2500.0f, 9000.0f}) {  // one a stretch can satisfy, one it cannot
    const RunwayPoint behind{-20000.0f, -15000.0f};
    const real e = join_extension_m(behind, kOutboundRad, z, 128.6f, profile(), f, kLimitM);
    ASSERT_GT(e, 0.0f) << z;
    FlowFieldSettings carried = f;
    carried.extension_m = e;
    EXPECT_EQ(join_extension_m(behind, kOutboundRad, z, 128.6f, profile(), carried, kLimitM), e) << z;
  }
}

TEST(PathStretch, ExcessSpeedCountsAsHeight) {
  const FlowFieldSettings f = stretching();
  const RunwayPoint beside{0.0f, 8000.0f};
  const real z = profile_height_m(profile(), distance_with(f, beside, 0.0f)) + 150.0f;
  EXPECT_EQ(join_extension_m(beside, kOutboundRad, z, 128.6f, profile(), f, kLimitM), 0.0f);
  // 180 m/s against the profile's 128.6: (180^2 - 128.6^2) / 2g = 809 m more to lose.
  EXPECT_GT(join_extension_m(beside, kOutboundRad, z, 180.0f, profile(), f, kLimitM), 0.0f);
}

TEST(PathStretch, AnArrivalEstablishedOnTheFinalApproachIsNeverSentBackOut) {
  const FlowFieldSettings f = stretching();
  for (real x : {16000.0f, 25000.0f, 40000.0f}) {
    const RunwayPoint on_final{x, 800.0f};
    EXPECT_EQ(join_extension_m(on_final, kPi, 3000.0f, 128.6f, profile(), f, kLimitM), 0.0f) << x;
    // The same place flying across the axis is not established: it may be stretched.
    EXPECT_GT(join_extension_m(RunwayPoint{x, 3000.0f}, kPi / 2.0f, 3000.0f, 128.6f, profile(), f, kLimitM), 0.0f) << x;
  }
}

TEST(PathStretch, TheJoinPointStaysInsideTheLimitAndOffMeansOff) {
  FlowFieldSettings f = stretching();
  const RunwayPoint behind{-20000.0f, -15000.0f};
  EXPECT_LE(join_extension_m(behind, kOutboundRad, 9000.0f, 128.6f, profile(), f, kLimitM) + f.join_distance_m,
            kLimitM);
  EXPECT_LE(join_extension_m(behind, kOutboundRad, 9000.0f, 128.6f, profile(), f, 20000.0f) + f.join_distance_m,
            20000.0f);
  f.stretch_max_m = 0.0f;
  EXPECT_EQ(join_extension_m(behind, kOutboundRad, 9000.0f, 128.6f, profile(), f, kLimitM), 0.0f);
  f = stretching();
  f.kind = FlowKind::Circles;
  EXPECT_EQ(join_extension_m(behind, kOutboundRad, 9000.0f, 128.6f, profile(), f, kLimitM), 0.0f);
}

TEST(PathStretch, TheJoinLimitKeepsTheFinalTurnInsideTheTma) {
  // Runway 27 of the report's TMA, threshold 1.5 km east of the ARP, final approach east.
  const RunwayFrame rwy = make_runway_frame(1500.0f, 0.0f, compass_deg_to_chi(270.0f));
  EXPECT_NEAR(join_limit_m(rwy, 30000.0f, 3000.0f), 30000.0f - 6000.0f - 1500.0f, 1.0f);
  EXPECT_EQ(join_limit_m(rwy, 5000.0f, 3000.0f), 0.0f);
}

TEST(PathStretch, StretchedFieldLinesStillEnterTheLandingCone) {
  // Flown in 50 m steps from behind, beside and in front of the runway with the join point
  // moved 10 and 25 km out: each line ends inside the landing cone on the inbound course,
  // and its distance to go falls by the step (no jump that pays a plan to cut across).
  const LandingEnvelope env;
  for (real extension : {10000.0f, 25000.0f}) {
    FlowFieldSettings f = stretching();
    f.extension_m = extension;
    for (RunwayPoint start : {RunwayPoint{-30000.0f, 5000.0f}, RunwayPoint{0.0f, -20000.0f}, RunwayPoint{20000.0f, 25000.0f}}) {
      RunwayPoint at = start;
      FlowSample s = flow_sample(at, f);
      bool fell = true;
      int k = 0;
      for (; k < 6000 && s.distance_m > env.radius_m; ++k) {
        at = RunwayPoint{at.x_m + 50.0f * std::cos(s.heading), at.y_m + 50.0f * std::sin(s.heading)};
        const FlowSample next = flow_sample(at, f);
        if (next.distance_m > s.distance_m + 400.0f) fell = false;
        s = next;
      }
      const std::string where = std::to_string(extension) + " from " + std::to_string(start.x_m) + "," +
                                std::to_string(start.y_m);
      EXPECT_LT(k, 6000) << where;
      EXPECT_LE(std::fabs(std::atan2(at.y_m, at.x_m)), env.cone_rad) << where;
      EXPECT_LE(std::fabs(wrap_pi(s.heading - kPi)), env.cone_rad) << where;
      EXPECT_TRUE(fell) << where;
      // It flew at least out to the moved join point and back.
      EXPECT_GT(50.0f * static_cast<real>(k), f.join_distance_m + extension - env.radius_m) << where;
    }
  }
}

// The landing sequence's delay (landing_sequence.hpp): an arrival on its profile beside the
// runway gets the join point moved out just until its path is as long as the sequence asks
// (a controller's extended downwind), and keeps the nominal one without a delay.
TEST(PathStretch, ASequenceDelayMovesTheJoinPointOutJustFarEnough) {
  const FlowFieldSettings f = stretching();
  const RunwayPoint beside{6000.0f, 9000.0f};
  const real nominal = distance_with(f, beside, 0.0f);
  const real z = profile_height_m(profile(), nominal);
  const real asked = nominal + 12000.0f;
  const real e = join_extension_m(beside, kPi, z, 128.6f, profile(), f, kLimitM, asked);
  ASSERT_GT(e, 0.0f);
  EXPECT_GE(distance_with(f, beside, e), asked);
  EXPECT_LT(distance_with(f, beside, e - f.stretch_step_m), asked);  // the shortest that does
  EXPECT_EQ(join_extension_m(beside, kPi, z, 128.6f, profile(), f, kLimitM, 0.0f), 0.0f);
}

}  // namespace
}  // namespace tma
