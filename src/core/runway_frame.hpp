#pragma once
/// @file runway_frame.hpp
/// @brief A runway's own frame (SPEC C5): origin at the landing threshold, +x out along the
/// final approach, so an aircraft on final is at x > 0, y ~ 0 with heading pi.
#include <cmath>

#include "angles.hpp"
#include "hd.hpp"

namespace tma {

struct RunwayFrame {
  real threshold_x_m = 0;   ///< landing threshold in the local frame
  real threshold_y_m = 0;
  real axis_chi_rad = 0;    ///< direction of the runway frame's +x (opposite of landing)
  real cos_axis = 1;        ///< cached cos/sin of axis_chi_rad
  real sin_axis = 0;
};

/// Builds a runway frame from its threshold and its landing direction (heading flown on
/// final, model convention).
inline RunwayFrame make_runway_frame(real threshold_x_m, real threshold_y_m, real landing_chi_rad) {
  RunwayFrame f;
  f.threshold_x_m = threshold_x_m;
  f.threshold_y_m = threshold_y_m;
  f.axis_chi_rad = wrap_pi(landing_chi_rad + kPi);
  f.cos_axis = std::cos(f.axis_chi_rad);
  f.sin_axis = std::sin(f.axis_chi_rad);
  return f;
}

/// Position in the runway frame.
struct RunwayPoint {
  real x_m;
  real y_m;
};

TMA_HD inline RunwayPoint to_runway_frame(const RunwayFrame& f, real x_m, real y_m) {
  const real dx = x_m - f.threshold_x_m;
  const real dy = y_m - f.threshold_y_m;
  return {dx * f.cos_axis + dy * f.sin_axis, -dx * f.sin_axis + dy * f.cos_axis};
}

/// Heading in the runway frame.
TMA_HD inline real to_runway_heading(const RunwayFrame& f, real chi_rad) {
  return wrap_pi(chi_rad - f.axis_chi_rad);
}

} // namespace tma
