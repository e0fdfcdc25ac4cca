#pragma once
/// @file plan_panel.hpp
/// @brief The plan view's side panel: the legend, the run's totals, and the landing
/// envelope's and the guidance's settings (what the map cannot show).
#include <cairo.h>

#include "plot_geometry.hpp"
#include "plot_input.hpp"

namespace tma::plot {

void draw_plan_panel(cairo_t* cr, const PlotInput& in, const Box& panel, double ui);

} // namespace tma::plot
