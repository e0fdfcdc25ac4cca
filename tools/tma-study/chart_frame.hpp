#pragma once
/// @file chart_frame.hpp
/// @brief The frame both of the study's charts use: a plot box with a data range, light
/// horizontal grid lines at round values, tick labels and axis titles.
#include <cairo.h>

#include <string>

#include "plot_geometry.hpp"

namespace tma::study {

struct ChartFrame {
  plot::Box px{};                 ///< the plot area, pixels
  double x_lo = 0, x_hi = 1;      ///< data range across
  double y_lo = 0, y_hi = 1;      ///< data range up

  double x_px(double x) const { return px.x0 + (x - x_lo) / (x_hi - x_lo) * px.width(); }
  double y_px(double y) const { return px.y1 - (y - y_lo) / (y_hi - y_lo) * px.height(); }
};

/// Grid lines and labels at round values of y (about `target` of them), the frame, and the
/// y title written up the left side.
void draw_y_axis(cairo_t* cr, const ChartFrame& f, int target, const std::string& title);

/// A title and a subtitle above the plot area, left-aligned on it.
void draw_chart_title(cairo_t* cr, const ChartFrame& f, const std::string& title, const std::string& subtitle);

} // namespace tma::study
