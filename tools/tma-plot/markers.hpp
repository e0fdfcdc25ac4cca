#pragma once
/// @file markers.hpp
/// @brief The point symbols both pictures use: a track's start, its end by outcome, the
/// minute marks.
#include <cairo.h>

#include "canvas.hpp"
#include "core/plant_result.hpp"

namespace tma::plot {

enum class Marker {
  Start,    ///< open circle
  Minute,   ///< small dot with a white rim
  Landed,   ///< filled diamond
  Exited,   ///< filled square
  Flying,   ///< open square: the run ended with the aircraft still flying
  Failed,   ///< a cross
};

/// The end symbol of an outcome.
Marker end_marker(Outcome outcome);
/// What the legend calls an end symbol.
const char* marker_label(Marker marker);

/// Draws a symbol of size `r` (its half width, px) centred on (x, y).
void draw_marker(cairo_t* cr, Marker marker, double x, double y, double r, Rgb colour);

} // namespace tma::plot
