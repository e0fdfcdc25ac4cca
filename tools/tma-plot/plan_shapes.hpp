#pragma once
/// @file plan_shapes.hpp
/// @brief Shapes of the plan view that both the map and its labels need: the landing
/// envelope's outline and the runways' ends.
#include "plan_view.hpp"

namespace tma::plot {

/// A point given in a runway's frame (SPEC C5), in the local frame.
Point from_runway_frame(const RunwayFrame& f, double xr, double yr);

/// The landing envelope's sector (SPEC E6: radius and cone about the arrival runway's
/// axis), closed, local frame.
std::vector<Point> envelope_outline(const PlotInput& in);

struct RunwayEnds {
  Point threshold, far_end;  ///< pixels
};
RunwayEnds runway_ends(const Runway& r, const PlanLayout& L);

} // namespace tma::plot
