// The arrival flow field (SPEC E4, E5) and its bounded-radius generalisation.
#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.hpp"
#include "core/flow_field.hpp"
#include "core/model_settings.hpp"

namespace tma {
namespace {

TEST(FlowField, SpecE4AndE5InTheRunwayFrame) {
  // On the approach axis in front: towards the threshold; distance = d.
  FlowSample s = flow_sample({8000, 0}, 0.0f);
  EXPECT_NEAR(std::fabs(s.heading), kPi, 1e-5f);  // +-pi: towards the threshold
  EXPECT_NEAR(s.distance_m, 8000, 1e-2f);
  // Abeam the threshold: a half circle of diameter d, flown eastwards at its top.
  s = flow_sample({0, 10000}, 0.0f);
  EXPECT_NEAR(std::fabs(wrap_pi(s.heading)), 0.0f, 1e-5f);
  EXPECT_NEAR(s.distance_m, 10000 * kPi / 2, 1.0f);
  // theta = 45 deg: chi_hat = 270 deg (south in the runway frame), s = d (pi/4) / sin(pi/4).
  s = flow_sample({7071.07f, 7071.07f}, 0.0f);
  EXPECT_NEAR(wrap_pi(s.heading), wrap_pi(1.5f * kPi), 1e-4f);
  EXPECT_NEAR(s.distance_m, 10000 * (kPi / 4) / std::sin(kPi / 4), 1.0f);
}

TEST(FlowField, BoundedEqualsE4InsideTheLimitCircles) {
  const real r = 15000;
  for (RunwayPoint p : {RunwayPoint{9000, 3000}, RunwayPoint{2000, 12000}, RunwayPoint{-5000, -9000}}) {
    ASSERT_LE(p.x_m * p.x_m + p.y_m * p.y_m, 2 * r * std::fabs(p.y_m));  // inside
    const FlowSample a = flow_sample(p, 0.0f), b = flow_sample(p, r);
    EXPECT_NEAR(wrap_pi(a.heading - b.heading), 0.0f, 1e-5f);
    EXPECT_NEAR(a.distance_m, b.distance_m, 1e-2f * a.distance_m);
  }
}

TEST(FlowField, BoundedIsContinuousAcrossTheLimitCircle) {
  const real r = 15000;
  // Points just inside and just outside the circle of centre (0, r), along a ray.
  for (real ang_deg : {20.0f, 60.0f, 100.0f, 150.0f}) {
    const real a = ang_deg * kDegToRad;
    const real rho_in = r * (1.0f - 1e-6f), rho_out = r * (1.0f + 1e-6f);
    const RunwayPoint in{rho_in * std::cos(a), r + rho_in * std::sin(a)};
    const RunwayPoint out{rho_out * std::cos(a), r + rho_out * std::sin(a)};
    const FlowSample fi = flow_sample(in, r), fo = flow_sample(out, r);
    // The tangent turns like sqrt(distance) near the circle: 3e-3 rad at 1e-6 R.
    EXPECT_NEAR(wrap_pi(fi.heading - fo.heading), 0.0f, 5e-3f) << ang_deg;
    EXPECT_NEAR(fi.distance_m, fo.distance_m, 0.01f * fi.distance_m) << ang_deg;
  }
}

TEST(FlowField, BehindTheRunwayTheBoundedFieldBringsTheAircraftBack) {
  // Pure E4 on the axis behind the runway points away (theta = pi); the bounded field turns
  // towards the limit circle and has a finite distance to go.
  const RunwayPoint behind{-30000, 0};
  EXPECT_NEAR(std::fabs(flow_sample(behind, 0.0f).heading), kPi, 1e-5f);  // -x_r: further away
  const FlowSample b = flow_sample(behind, 15000.0f);
  // Heading has a component back towards the runway side (+y, then around).
  EXPECT_GT(std::sin(b.heading), 0.3f);
  EXPECT_LT(b.distance_m, 150000.0f);
  EXPECT_GT(b.distance_m, 30000.0f);
}

TEST(FlowField, AnyRunwayHeadingGivesTheSameFieldInItsFrame) {
  const real r = 15000;
  for (real landing_deg : {270.0f, 257.64f, 90.0f, 13.0f}) {
    const RunwayFrame f = make_runway_frame(1000, -500, compass_deg_to_chi(landing_deg));
    // A point 9 km out on final, 2 km to the left of the centreline.
    const real xr = 9000, yr = 2000;
    const real x = f.threshold_x_m + xr * f.cos_axis - yr * f.sin_axis;
    const real y = f.threshold_y_m + xr * f.sin_axis + yr * f.cos_axis;
    const RunwayPoint p = to_runway_frame(f, x, y);
    EXPECT_NEAR(p.x_m, xr, 0.05f);
    EXPECT_NEAR(p.y_m, yr, 0.05f);
    const real local = flow_heading(f, r, x, y);
    EXPECT_NEAR(wrap_pi(local - f.axis_chi_rad - flow_sample({xr, yr}, r).heading), 0.0f, 1e-5f) << landing_deg;
  }
}

}  // namespace
// On the extended centreline in front of the runway (y = 0 exactly, and within rounding of
// it) the bounded field leads straight in: heading along the axis, distance to go the
// distance to the threshold. Rounding used to put the tangent point just past the
// threshold for about one point in 16 on the axis and add a whole turn (2 pi R_max) to the
// distance, so an arrival on final saw a glide angle for 94 km more and stayed high.
TEST(FlowField, OnTheApproachAxisTheDistanceToGoIsTheDistance) {
  const real r_max = ModelSettings{}.flow.max_radius_m;
  int checked = 0;
  for (real x = 500.0f; x < 45000.0f; x += 37.3f) {
    for (real y : {0.0f, -0.0f, 1e-3f, -1e-3f, 0.05f, -0.05f}) {
      const FlowSample f = flow_sample(RunwayPoint{x, y}, r_max);
      ASSERT_NEAR(f.distance_m, x, 1.0f) << "x " << x << " y " << y;
      // E4 near the axis: chi_hat = 2 theta + pi with theta about y / x.
      ASSERT_NEAR(std::fabs(f.heading), kPi, 2.0f * std::fabs(y) / x + 1e-5f) << "x " << x << " y " << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 7000);
}

}  // namespace tma
