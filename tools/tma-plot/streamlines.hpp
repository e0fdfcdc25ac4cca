#pragma once
/// @file streamlines.hpp
/// @brief Field lines of the arrival guidance, integrated through the core's own flow-field
/// function (core/flow_field.hpp), so the picture shows whatever guidance the model flies.
#include <vector>

#include "core/model_settings.hpp"
#include "core/runway_frame.hpp"
#include "plot_geometry.hpp"

namespace tma::plot {

struct StreamlineSettings {
  double spacing_deg = 10.0;  ///< seeds on the TMA boundary, this far apart in bearing
  double step_m = 200.0;      ///< integration step along the line
};

struct Streamlines {
  std::vector<std::vector<Point>> lines;  ///< local frame, metres
  /// Where the field's heading was not a number: each such line stops there (a fault of
  /// the field, reported rather than drawn across the map).
  std::vector<Point> non_finite;
};

/// One field line per seed on the TMA boundary, followed with the midpoint rule along
/// tma::flow_heading until it reaches the threshold, is 10 % outside the TMA or has flown
/// three times round it. Lines shorter than three points are dropped.
Streamlines flow_streamlines(const RunwayFrame& runway, const FlowFieldSettings& field, real tma_radius_m,
                             const StreamlineSettings& settings);

} // namespace tma::plot
