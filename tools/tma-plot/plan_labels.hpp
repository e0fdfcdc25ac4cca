#pragma once
/// @file plan_labels.hpp
/// @brief The plan view's text on the map: the TMA boundary's name where the fewest tracks
/// cross, the runways' names, and each aircraft's id at its start (aircraft starting at the
/// same place share one label), kept clear of each other, of the tracks and of `keep_clear`.
#include <cairo.h>

#include <vector>

#include "plan_view.hpp"

namespace tma::plot {

void draw_plan_labels(cairo_t* cr, const PlotInput& in, const PlanLayout& L, const std::vector<Box>& keep_clear);

} // namespace tma::plot
