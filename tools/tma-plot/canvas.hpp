#pragma once
/// @file canvas.hpp
/// @brief The few cairo drawing primitives the pictures share: colours, text with a halo,
/// dashed strokes, and writing one drawing as PNG and SVG.
#include <cairo.h>

#include <functional>
#include <string>

#include "core/aircraft_state.hpp"

namespace tma::plot {

struct Rgb {
  double r, g, b;
};

/// 0xRRGGBB to a colour.
constexpr Rgb hex(unsigned v) {
  return {static_cast<double>((v >> 16) & 0xFF) / 255.0, static_cast<double>((v >> 8) & 0xFF) / 255.0,
          static_cast<double>(v & 0xFF) / 255.0};
}

/// The picture's palette. Role colours are exact, so tests can find their pixels.
namespace colour {
constexpr Rgb kArrival = hex(0x1565C0);     ///< blue
constexpr Rgb kDeparture = hex(0xD84315);   ///< deep orange
constexpr Rgb kInk = hex(0x1F2A36);         ///< text, frames
constexpr Rgb kMutedInk = hex(0x5B6B7B);    ///< secondary text
constexpr Rgb kGrid = hex(0xDDE3EA);
constexpr Rgb kPage = hex(0xFFFFFF);
constexpr Rgb kOutside = hex(0xEEF1F5);     ///< map outside the TMA
constexpr Rgb kTma = hex(0x34495E);
constexpr Rgb kFlow = hex(0x9FB3C8);
constexpr Rgb kEnvelope = hex(0x2E7D32);
constexpr Rgb kRunway = hex(0x222222);
constexpr Rgb kFailure = hex(0xC62828);
constexpr Rgb kReference = hex(0x7B8794);   ///< limit lines in the profile
}  // namespace colour

/// The colour of a role.
Rgb role_colour(Role role);

void set_colour(cairo_t* cr, Rgb c, double alpha = 1.0);

enum class Align { Left, Centre, Right };
enum class VAlign { Top, Middle, Baseline, Bottom };

struct TextStyle {
  double size_px = 12;
  bool bold = false;
  Rgb colour = colour::kInk;
  double halo_px = 0;  ///< a white outline under the text, for legibility over lines
};

/// Width and height (ascent + descent of the font) of a text in a style.
struct TextSize {
  double width, height, ascent;
};
TextSize measure_text(cairo_t* cr, const std::string& text, const TextStyle& style);

/// Draws text anchored at (x, y) as `align` and `valign` say.
void draw_text(cairo_t* cr, double x, double y, const std::string& text, const TextStyle& style,
               Align align = Align::Left, VAlign valign = VAlign::Baseline);
/// Text rotated 90 degrees counter-clockwise, centred on (x, y) (a vertical axis title).
void draw_vertical_text(cairo_t* cr, double x, double y, const std::string& text, const TextStyle& style);

/// Strokes the current path with a dash pattern (on, off in px), then clears the dash.
void stroke_dashed(cairo_t* cr, double on_px, double off_px);

/// Draws with `draw(cr)` on a width x height canvas and writes `<base>.png` and
/// `<base>.svg`. Throws std::runtime_error naming the file when cairo cannot write it.
void write_png_and_svg(const std::string& base, int width, int height, const std::function<void(cairo_t*)>& draw);

} // namespace tma::plot
