#pragma once
/// @file plan_view.hpp
/// @brief Picture 1, the plan view: TMA boundary, runways, landing envelope, the arrival
/// flow field's lines, every aircraft's track coloured by role with its id at its start and
/// a mark every minute, axes in km, a scale bar, a legend and the run's totals.
#include <cairo.h>

#include <string>

#include "plot_geometry.hpp"
#include "plot_input.hpp"

namespace tma::plot {

/// Where things go on a plan view of a given size (pixels).
struct PlanLayout {
  double ui = 1;            ///< scale of text and line widths (1 at 1300 px)
  Box map_px{};             ///< the square map
  Box panel_px{};           ///< the legend panel right of it
  double half_span_m = 0;   ///< the map shows [-half_span, half_span]^2 around the ARP
  double px_per_m = 0;

  Point to_px(double x_m, double y_m) const {
    return {map_px.x0 + (x_m + half_span_m) * px_per_m, map_px.y0 + (half_span_m - y_m) * px_per_m};
  }
};

/// Throws std::invalid_argument when the size leaves no room for the map.
PlanLayout plan_layout(const PlotInput& in, int width_px, int height_px);

void draw_plan(cairo_t* cr, const PlotInput& in, const PlanLayout& layout);

/// Writes `<base>.png` and `<base>.svg`.
void render_plan(const PlotInput& in, const std::string& base, int width_px, int height_px);

} // namespace tma::plot
