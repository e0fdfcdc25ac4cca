#pragma once
/// @file arrival_heading.hpp
/// @brief J^A_1 per step: heading against the flow field (report term D with SPEC E4, E8).
#include <cmath>

#include "../angles.hpp"
#include "../flow_field.hpp"
#include "../hd.hpp"

namespace tma {

/// From the flow sample at the aircraft's position (computed once per step): 1 on the
/// field's heading, 0 at `scale_rad` off it or beyond. The report's scale is pi (SPEC E8);
/// with it a 3 deg error costs 1.7 % of the term, under the wind's noise between particles,
/// and arrivals banked a few degrees either way on straight legs (config/solver/cpu.yaml).
TMA_HD inline real arrival_heading_score(const RunwayFrame& f, const FlowSample& flow, real chi_rad,
                                        real scale_rad = kPi) {
  const real off = std::fabs(wrap_pi(chi_rad - flow_heading_local(f, flow))) / scale_rad;
  return off >= 1.0f ? 0.0f : 1.0f - off;
}

TMA_HD inline real arrival_heading_score(const RunwayFrame& f, real flow_max_radius_m, real x_m, real y_m,
                                        real chi_rad) {
  return arrival_heading_score(f, flow_sample_at(f, flow_max_radius_m, x_m, y_m), chi_rad);
}

} // namespace tma
