#pragma once
/// @file flow_field.hpp
/// @brief The arrival flow field and the glide angle along it (SPEC E4, E5; report eq. flow),
/// with a bounded turn radius.
///
/// SPEC E4's field lines are circles through the threshold tangent to the approach axis:
/// chi_hat = 2 theta + pi, theta = atan2(y, x) in the runway frame. A point at (x, y) lies on
/// the circle of centre (0, r), r = (x^2 + y^2) / (2 y). Behind the runway r grows without
/// bound, and on the axis behind it (theta = pi) the field points straight away from the
/// airport: an arrival entering there follows it out of the TMA for ever (measured: the
/// report's due-west arrival never came back in 2,000 s). So the field keeps E4 wherever
/// |r| <= R_max and, outside the two limit circles of radius R_max (centres (0, +-R_max)),
/// points along the tangent from the aircraft to the limit circle on its side, then around
/// that circle to the threshold. On the boundary the two agree (continuous), R_max = 0
/// means unbounded (pure E4), and on the approach axis in front both give chi_hat = pi.
#include <cmath>

#include "angles.hpp"
#include "circle_path.hpp"
#include "intercept_field.hpp"
#include "hd.hpp"
#include "runway_frame.hpp"

namespace tma {

/// Heading and distance to go of the field at one point, runway frame.
struct FlowSample {
  real heading;      ///< chi_hat in the runway frame
  real distance_m;   ///< s, along the field line to the threshold (SPEC E5)
  real direct_m;     ///< d, straight-line distance to the threshold
  RunwayPoint at;    ///< where it was taken, runway frame (theta = atan2(y, x) when needed)
};

/// Evaluates the report's field (bounded SPEC E4 circles) at p (runway frame). `max_radius_m` <= 0 means pure SPEC E4.
TMA_HD inline FlowSample flow_sample(RunwayPoint p, real max_radius_m) {
  const real d2 = p.x_m * p.x_m + p.y_m * p.y_m;
  const real d = std::sqrt(d2);
  const bool bounded = max_radius_m > 0.0f && d2 > 2.0f * max_radius_m * std::fabs(p.y_m);
  if (!bounded) {
    // SPEC E4 and E5: chi_hat = 2 theta + pi, s = d |theta| / sin|theta|.
    const real theta = fast_atan2(p.y_m, p.x_m);
    const real at = std::fabs(theta);
    real s = d;
    if (at > 1e-4f) {
      const real sn = std::sin(at);
      s = d * at / (sn > 1e-3f ? sn : 1e-3f);
    }
    return {wrap_pi(2.0f * theta + kPi), s, d, p};
  }
  // Outside the limit circle on the aircraft's side (the +y side on the axis itself):
  // clockwise around C = (0, +R) for y >= 0, counter-clockwise around (0, -R) for y < 0.
  const CirclePath c = circle_path(p, p.y_m >= 0.0f ? 1.0f : -1.0f, max_radius_m);
  return {c.heading, c.length_m, d, p};
}

/// Evaluates the configured guidance (FlowFieldSettings::kind) at p (runway frame).
TMA_HD inline FlowSample flow_sample(RunwayPoint p, const FlowFieldSettings& f) {
  if (f.kind != FlowKind::Intercept) return flow_sample(p, f.max_radius_m);
  FlowSample out;
  intercept_field_at(p, f, out.heading, out.distance_m);
  out.direct_m = std::sqrt(p.x_m * p.x_m + p.y_m * p.y_m);
  out.at = p;
  return out;
}

/// Flow-field heading in the local frame from a sample.
TMA_HD inline real flow_heading_local(const RunwayFrame& f, const FlowSample& s) {
  return wrap_pi(s.heading + f.axis_chi_rad);
}

/// The sample at a local-frame position.
TMA_HD inline FlowSample flow_sample_at(const RunwayFrame& f, real max_radius_m, real x_m, real y_m) {
  return flow_sample(to_runway_frame(f, x_m, y_m), max_radius_m);
}

/// Flow-field heading in the local frame.
TMA_HD inline real flow_heading(const RunwayFrame& f, real max_radius_m, real x_m, real y_m) {
  return wrap_pi(flow_sample(to_runway_frame(f, x_m, y_m), max_radius_m).heading + f.axis_chi_rad);
}

/// The configured guidance at a local-frame position.
TMA_HD inline FlowSample flow_sample_at(const RunwayFrame& f, const FlowFieldSettings& field, real x_m, real y_m) {
  return flow_sample(to_runway_frame(f, x_m, y_m), field);
}

/// The configured guidance's heading in the local frame.
TMA_HD inline real flow_heading(const RunwayFrame& f, const FlowFieldSettings& field, real x_m, real y_m) {
  return flow_heading_local(f, flow_sample_at(f, field, x_m, y_m));
}

/// Distance to go along the configured guidance.
TMA_HD inline real flow_distance_to_go_m(RunwayPoint p, const FlowFieldSettings& field) {
  return flow_sample(p, field).distance_m;
}

/// Distance to go along the field line (SPEC E5).
TMA_HD inline real flow_distance_to_go_m(RunwayPoint p, real max_radius_m) {
  return flow_sample(p, max_radius_m).distance_m;
}

/// Glide angle to the threshold along the field line: beta = atan2(z, s) (SPEC E5).
TMA_HD inline real flow_glide_angle(RunwayPoint p, real max_radius_m, real z_m) {
  return fast_atan2(z_m, flow_distance_to_go_m(p, max_radius_m));
}

} // namespace tma
