#include "chart_frame.hpp"

#include "axis_ticks.hpp"
#include "canvas.hpp"
#include "plot_text.hpp"

namespace tma::study {

using plot::Align;
using plot::VAlign;
namespace colour = plot::colour;

void draw_y_axis(cairo_t* cr, const ChartFrame& f, int target, const std::string& title) {
  const double step = plot::nice_step(f.y_hi - f.y_lo, target);
  const plot::TextStyle tick{15, false, colour::kInk, 0};
  cairo_set_line_width(cr, 1.0);
  for (const double v : plot::ticks_between(f.y_lo, f.y_hi, step)) {
    const double y = f.y_px(v);
    plot::set_colour(cr, colour::kGrid);
    cairo_move_to(cr, f.px.x0, y);
    cairo_line_to(cr, f.px.x1, y);
    cairo_stroke(cr);
    plot::draw_text(cr, f.px.x0 - 8, y, plot::tick_label(v, step), tick, Align::Right, VAlign::Middle);
  }
  plot::set_colour(cr, colour::kInk);
  cairo_set_line_width(cr, 1.2);
  cairo_rectangle(cr, f.px.x0, f.px.y0, f.px.width(), f.px.height());
  cairo_stroke(cr);
  plot::draw_vertical_text(cr, f.px.x0 - 70, (f.px.y0 + f.px.y1) / 2, title, {16, false, colour::kInk, 0});
}

void draw_chart_title(cairo_t* cr, const ChartFrame& f, const std::string& title, const std::string& subtitle) {
  plot::draw_text(cr, f.px.x0, 18, title, {24, true, colour::kInk, 0}, Align::Left, VAlign::Top);
  plot::draw_text(cr, f.px.x0, 52, subtitle, {15, false, colour::kMutedInk, 0}, Align::Left, VAlign::Top);
}

} // namespace tma::study
