// The intercept guidance (intercept_field.hpp): following it from anywhere around the
// runway enters the landing envelope's cone on the runway heading, outside nothing but the
// envelope's own conditions; the report's bounded circles do not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/angles.hpp"
#include "core/flow_field.hpp"
#include "core/model_settings.hpp"

namespace tma {
namespace {

FlowFieldSettings intercept() {
  FlowFieldSettings f;
  f.kind = FlowKind::Intercept;
  return f;
}

/// Where a field line from p ends: flown in 50 m steps until its distance to go is within
/// `gate_m` (or 200 km flown).
struct LineEnd {
  RunwayPoint at;
  real heading;
  real flown_m;
  real turned_rad;
  bool distance_fell;  ///< the distance to go fell by about the step every step
};

LineEnd follow(const FlowFieldSettings& f, RunwayPoint p, real gate_m) {
  constexpr real kStep = 50.0f;
  LineEnd e{p, 0, 0, 0, true};
  FlowSample s = flow_sample(p, f);
  real previous_heading = s.heading;
  for (int k = 0; k < 4000 && s.distance_m > gate_m; ++k) {
    e.turned_rad += std::fabs(wrap_pi(s.heading - previous_heading));
    previous_heading = s.heading;
    e.at = RunwayPoint{e.at.x_m + kStep * std::cos(s.heading), e.at.y_m + kStep * std::sin(s.heading)};
    e.flown_m += kStep;
    const FlowSample next = flow_sample(e.at, f);
    // A distance to go: it falls by the step along the line (the parts meet with jumps of
    // a few hundred metres at most).
    if (next.distance_m > s.distance_m + 400.0f) e.distance_fell = false;
    s = next;
  }
  e.heading = s.heading;
  return e;
}

TEST(InterceptField, EveryLineFromTheTmaBoundaryEntersTheLandingCone) {
  const FlowFieldSettings f = intercept();
  const LandingEnvelope env;
  for (int bearing_deg = 0; bearing_deg < 360; bearing_deg += 10) {
    const real a = static_cast<real>(bearing_deg) * kDegToRad;
    for (real r : {12000.0f, 30000.0f, 50000.0f}) {
      // 12 km out inside the capture cone is too close to be established by the gate.
      if (r < 20000.0f && std::fabs(wrap_pi(a)) <= f.capture_cone_rad) continue;
      const LineEnd e = follow(f, RunwayPoint{r * std::cos(a), r * std::sin(a)}, env.radius_m);
      const real theta = std::atan2(e.at.y_m, e.at.x_m);
      EXPECT_LT(e.flown_m, 190000.0f) << bearing_deg << " deg, " << r << " m";
      EXPECT_LE(std::fabs(theta), env.cone_rad) << bearing_deg << " deg, " << r << " m";
      EXPECT_LE(std::fabs(wrap_pi(e.heading - kPi)), env.cone_rad) << bearing_deg << " deg, " << r << " m";
      EXPECT_TRUE(e.distance_fell) << bearing_deg << " deg, " << r << " m";
      // At most one turn and a half round, even from behind the runway (a downwind leg and a
      // final turn); straight in from the front, almost none.
      EXPECT_LE(e.turned_rad, 1.5f * kTwoPi) << bearing_deg << " deg, " << r << " m";
      if (bearing_deg == 0) {
        EXPECT_LE(e.turned_rad, 0.05f) << r << " m";
      }
    }
  }
}

TEST(InterceptField, TheReportsBoundedCirclesDoNotEnterTheCone) {
  // Why the intercept field exists: on the report's field an arrival abeam the runway is
  // within P_chi of the runway heading only a few km from the threshold (issue 15).
  FlowFieldSettings circles;
  const LandingEnvelope env;
  const LineEnd e = follow(circles, RunwayPoint{0, 30000}, env.radius_m);
  EXPECT_GT(std::fabs(wrap_pi(e.heading - kPi)), env.cone_rad);
}

TEST(InterceptField, OnTheAxisInFrontItPointsAtTheThreshold) {
  const FlowFieldSettings f = intercept();
  for (real x : {3000.0f, 15000.0f, 25000.0f, 45000.0f}) {
    const FlowSample s = flow_sample(RunwayPoint{x, 0}, f);
    EXPECT_NEAR(std::fabs(s.heading), kPi, 1e-4f) << x;
    EXPECT_NEAR(s.distance_m, x, 1.0f) << x;
  }
}

TEST(InterceptField, TheCaptureTurnsTowardsTheAxisAtMostTheCaptureAngle) {
  // Between the threshold and the join point (18 km here), inside the cone.
  const FlowFieldSettings f = intercept();
  for (real y : {-3000.0f, -500.0f, 500.0f, 3000.0f}) {
    const FlowSample s = flow_sample(RunwayPoint{15000, y}, f);
    const real offset = wrap_pi(s.heading - kPi);  // > 0 turns towards -y
    EXPECT_GT(offset * y, 0.0f) << y;
    EXPECT_LE(std::fabs(offset), f.capture_max_rad + 1e-5f) << y;
  }
}

TEST(InterceptField, InFrontOfTheJoinPointItFliesTheFinalTurnNotACutAcrossIt) {
  // On the final turn's circle beyond J (R 4 km, J 18 km), the field is the circle's own
  // tangent, although the capture cone covers the circle's outer half: the cone's 30 deg
  // intercept cut across the turn there, and arrivals from behind the runway crossed the
  // axis at 40-60 deg (issue 15).
  const FlowFieldSettings f = intercept();
  for (real phi_deg : {30.0f, 60.0f, 90.0f, 120.0f, 150.0f}) {
    const real phi = phi_deg * kDegToRad;
    for (real side : {1.0f, -1.0f}) {
      // Clockwise round the upper circle (centre (J, R)), anticlockwise round the lower one:
      // phi from J, where the heading is the inbound course.
      const RunwayPoint p{f.join_distance_m + f.turn_radius_m * std::sin(phi),
                          side * f.turn_radius_m * (1.0f - std::cos(phi))};
      const FlowSample s = flow_sample(p, f);
      EXPECT_NEAR(wrap_pi(s.heading - (kPi + side * phi)), 0.0f, 0.02f) << phi_deg << " deg, side " << side;
    }
  }
  // Just beyond J, 200 m off the axis: a capture, not a tight circle.
  const FlowSample near = flow_sample(RunwayPoint{f.join_distance_m + 500.0f, 200.0f}, f);
  EXPECT_LE(std::fabs(wrap_pi(near.heading - kPi)), f.capture_max_rad);
}

TEST(InterceptField, BeyondTheJoinPointTheDistanceToGoHasNoJumps) {
  // The progress term scores the distance to go: where it jumps down, plans are paid to
  // cut across. Beyond J the capture cone's distance, straight to the threshold, met the
  // final turn's, round the circle, with jumps of up to 5 km (the turn's length).
  const FlowFieldSettings f = intercept();
  constexpr real kMove = 100.0f;
  real worst_m = 0.0f;
  for (real x = f.join_distance_m + kMove; x < 45000.0f; x += 200.0f) {
    for (real y = -20000.0f; y < 20000.0f; y += 200.0f) {
      const real d = flow_sample(RunwayPoint{x, y}, f).distance_m;
      worst_m = std::max(worst_m, std::fabs(flow_sample(RunwayPoint{x + kMove, y}, f).distance_m - d) - kMove);
      worst_m = std::max(worst_m, std::fabs(flow_sample(RunwayPoint{x, y + kMove}, f).distance_m - d) - kMove);
    }
  }
  EXPECT_LT(worst_m, 100.0f);
}

TEST(InterceptField, BesideTheRunwayItSendsTheAircraftOutboundFirst) {
  // Abeam the threshold, 6 km to the side: a downwind leg, away from the runway's landing
  // direction, then the final turn beyond the join point.
  const FlowFieldSettings f = intercept();
  const FlowSample s = flow_sample(RunwayPoint{0, 6000}, f);
  EXPECT_GT(std::cos(s.heading), 0.5f);
  EXPECT_GT(s.distance_m, 2.0f * f.join_distance_m);
}

TEST(InterceptField, TheReportsFieldIsUnchangedByTheNewOverloads) {
  FlowFieldSettings circles;
  for (RunwayPoint p : {RunwayPoint{9000, 3000}, RunwayPoint{-20000, 100}, RunwayPoint{2000, -25000}}) {
    const FlowSample a = flow_sample(p, circles), b = flow_sample(p, circles.max_radius_m);
    EXPECT_EQ(a.heading, b.heading);
    EXPECT_EQ(a.distance_m, b.distance_m);
  }
}

} // namespace
} // namespace tma
