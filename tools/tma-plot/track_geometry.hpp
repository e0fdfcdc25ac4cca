#pragma once
/// @file track_geometry.hpp
/// @brief Points along a track: its minute marks, and polylines sampled densely (for the
/// label placer to keep off them).
#include <vector>

#include "plot_geometry.hpp"
#include "plot_input.hpp"

namespace tma::plot {

/// Where a track was at a whole minute of run time (interpolated between its rows).
struct MinuteMark {
  double time_s, x_m, y_m;
};

/// Every whole minute of run time within the track's first and last rows.
std::vector<MinuteMark> minute_marks(const Track& track);

/// The polyline's vertices and points between them, at most `spacing` apart.
std::vector<Point> densify(const std::vector<Point>& polyline, double spacing);

} // namespace tma::plot
