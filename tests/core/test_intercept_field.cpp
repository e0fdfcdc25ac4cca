// The intercept guidance (intercept_field.hpp): following it from anywhere around the
// runway enters the landing envelope's cone on the runway heading, outside nothing but the
// envelope's own conditions; the report's bounded circles do not.
#include <gtest/gtest.h>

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
  const FlowFieldSettings f = intercept();
  for (real y : {-4000.0f, -500.0f, 500.0f, 4000.0f}) {
    const FlowSample s = flow_sample(RunwayPoint{25000, y}, f);
    const real offset = wrap_pi(s.heading - kPi);  // > 0 turns towards -y
    EXPECT_GT(offset * y, 0.0f) << y;
    EXPECT_LE(std::fabs(offset), f.capture_max_rad + 1e-5f) << y;
  }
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
