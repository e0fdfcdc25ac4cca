#pragma once
/// @file arrival_heading.hpp
/// @brief J^A_1 per step: heading against the flow field (report term D with SPEC E4, E8).
#include <cmath>

#include "../angles.hpp"
#include "../flow_field.hpp"
#include "../hd.hpp"

namespace tma {

/// From the flow sample at the aircraft's position (computed once per step).
TMA_HD inline real arrival_heading_score(const RunwayFrame& f, const FlowSample& flow, real chi_rad) {
  return 1.0f - std::fabs(wrap_pi(chi_rad - flow_heading_local(f, flow))) / kPi;
}

TMA_HD inline real arrival_heading_score(const RunwayFrame& f, real flow_max_radius_m, real x_m, real y_m,
                                        real chi_rad) {
  return arrival_heading_score(f, flow_sample_at(f, flow_max_radius_m, x_m, y_m), chi_rad);
}

} // namespace tma
