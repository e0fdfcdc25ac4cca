#include "outlier_plan.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "axis_ticks.hpp"
#include "canvas.hpp"
#include "chart_frame.hpp"
#include "markers.hpp"
#include "plot_text.hpp"

namespace tma::study {
namespace {

using plot::Align;
using plot::Point;
using plot::VAlign;
namespace colour = plot::colour;

constexpr double kTwoPi = 6.283185307179586;
/// Five colours told apart on white and by most colour-blind readers (Okabe-Ito).
constexpr plot::Rgb kFlightColours[] = {plot::hex(0xD55E00), plot::hex(0x0072B2), plot::hex(0x009E73),
                                        plot::hex(0xCC79A7), plot::hex(0xE69F00), plot::hex(0x56B4E9)};

plot::Rgb flight_colour(std::size_t i) { return kFlightColours[i % (sizeof kFlightColours / sizeof kFlightColours[0])]; }

struct Map {
  plot::Box px{};
  double half_m = 1, px_per_m = 1;
  Point to_px(double x, double y) const {
    return {px.x0 + (x + half_m) * px_per_m, px.y0 + (half_m - y) * px_per_m};
  }
};

void polyline(cairo_t* cr, const Map& m, const std::vector<Point>& pts) {
  cairo_new_path(cr);
  for (const Point& p : pts) {
    const Point q = m.to_px(p.x, p.y);
    cairo_line_to(cr, q.x, q.y);
  }
}

void draw_map_base(cairo_t* cr, const Map& m, const Airport& a, double tick_m) {
  cairo_rectangle(cr, m.px.x0, m.px.y0, m.px.width(), m.px.height());
  plot::set_colour(cr, colour::kOutside);
  cairo_fill(cr);
  const Point c = m.to_px(0, 0);
  cairo_arc(cr, c.x, c.y, a.tma_radius_m * m.px_per_m, 0, kTwoPi);
  plot::set_colour(cr, colour::kPage);
  cairo_fill(cr);
  plot::set_colour(cr, colour::kGrid);
  cairo_set_line_width(cr, 1.0);
  for (const double v : plot::ticks_between(-m.half_m, m.half_m, tick_m)) {
    const Point p = m.to_px(v, 0), q = m.to_px(0, v);
    cairo_move_to(cr, p.x, m.px.y0);
    cairo_line_to(cr, p.x, m.px.y1);
    cairo_move_to(cr, m.px.x0, q.y);
    cairo_line_to(cr, m.px.x1, q.y);
  }
  cairo_stroke(cr);
  cairo_arc(cr, c.x, c.y, a.tma_radius_m * m.px_per_m, 0, kTwoPi);
  plot::set_colour(cr, colour::kTma);
  cairo_set_line_width(cr, 2.0);
  plot::stroke_dashed(cr, 10, 5);
  for (const Runway& r : a.runways) {
    const Point t = m.to_px(r.threshold_x_m, r.threshold_y_m);
    const Point e = m.to_px(r.threshold_x_m + r.length_m * std::cos(r.landing_chi_rad),
                            r.threshold_y_m + r.length_m * std::sin(r.landing_chi_rad));
    cairo_move_to(cr, t.x, t.y);
    cairo_line_to(cr, e.x, e.y);
    plot::set_colour(cr, colour::kRunway);
    cairo_set_line_width(cr, std::max(45.0 * m.px_per_m, 5.0));
    cairo_stroke(cr);
  }
}

void draw_axes(cairo_t* cr, const Map& m, double tick_m) {
  plot::set_colour(cr, colour::kInk);
  cairo_set_line_width(cr, 1.2);
  cairo_rectangle(cr, m.px.x0, m.px.y0, m.px.width(), m.px.height());
  cairo_stroke(cr);
  const plot::TextStyle tick{14, false, colour::kInk, 0};
  for (const double v : plot::ticks_between(-m.half_m, m.half_m, tick_m)) {
    const std::string label = plot::tick_label(v / 1000.0, tick_m / 1000.0);
    const Point p = m.to_px(v, 0), q = m.to_px(0, v);
    plot::draw_text(cr, p.x, m.px.y1 + 8, label, tick, Align::Centre, VAlign::Top);
    plot::draw_text(cr, m.px.x0 - 8, q.y, label, tick, Align::Right, VAlign::Middle);
  }
  plot::draw_text(cr, (m.px.x0 + m.px.x1) / 2, m.px.y1 + 32, "east of the reference point (km)",
                  {15, false, colour::kInk, 0}, Align::Centre, VAlign::Top);
  plot::draw_vertical_text(cr, m.px.x0 - 56, (m.px.y0 + m.px.y1) / 2, "north of the reference point (km)",
                           {15, false, colour::kInk, 0});
}

/// Puts each start's number beside it, off the numbers placed before (flights entering at
/// one point would print on top of each other).
void draw_start_number(cairo_t* cr, Point s, const std::string& text, plot::Rgb c, std::vector<plot::Box>& placed) {
  const plot::TextStyle style{16, true, c, 3};
  const plot::TextSize size = plot::measure_text(cr, text, style);
  const Point offsets[] = {{9, -9}, {9, 22}, {-9 - size.width, -9}, {-9 - size.width, 22}, {9, -30}, {9, 44}};
  for (const Point& o : offsets) {
    const plot::Box box{s.x + o.x, s.y + o.y - size.height, s.x + o.x + size.width, s.y + o.y};
    if (&o != &offsets[5] &&
        std::any_of(placed.begin(), placed.end(), [&](const plot::Box& b) { return b.overlaps(box); })) {
      continue;
    }
    placed.push_back(box);
    plot::draw_text(cr, box.x0, box.y1, text, style, Align::Left, VAlign::Bottom);
    return;
  }
}

void draw_flights(cairo_t* cr, const Map& m, const std::vector<OutlierFlight>& flights) {
  std::vector<plot::Box> numbers;
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (std::size_t i = 0; i < flights.size(); ++i) {
    const OutlierFlight& f = flights[i];
    if (f.recorded_m.size() >= 2) {
      polyline(cr, m, f.recorded_m);
      plot::set_colour(cr, flight_colour(i), 0.9);
      cairo_set_line_width(cr, 2.0);
      plot::stroke_dashed(cr, 7, 5);
    }
    if (f.simulated_m.size() >= 2) {
      polyline(cr, m, f.simulated_m);
      plot::set_colour(cr, flight_colour(i));
      cairo_set_line_width(cr, 2.6);
      cairo_stroke(cr);
    }
    const std::vector<Point>& start = !f.simulated_m.empty() ? f.simulated_m : f.recorded_m;
    if (!start.empty()) {
      const Point s = m.to_px(start.front().x, start.front().y);
      plot::draw_marker(cr, plot::Marker::Start, s.x, s.y, 6, flight_colour(i));
      draw_start_number(cr, s, std::to_string(i + 1), flight_colour(i), numbers);
    }
  }
}

/// The words of `text` in lines no wider than `width_px`.
std::vector<std::string> wrap(cairo_t* cr, const std::string& text, const plot::TextStyle& style, double width_px) {
  std::vector<std::string> lines;
  std::istringstream words(text);
  std::string word, line;
  while (words >> word) {
    const std::string candidate = line.empty() ? word : line + " " + word;
    if (!line.empty() && plot::measure_text(cr, candidate, style).width > width_px) {
      lines.push_back(line);
      line = word;
    } else {
      line = candidate;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

std::string pct(double v) { return std::isfinite(v) ? plot::fixed(v, 1) + " %" : "-"; }

void draw_panel(cairo_t* cr, const plot::Box& p, const std::vector<OutlierFlight>& flights) {
  double y = p.y0;
  const plot::TextStyle head{17, true, colour::kInk, 0}, body{14, false, colour::kInk, 0},
      muted{14, false, colour::kMutedInk, 0};
  // Line styles.
  cairo_move_to(cr, p.x0, y + 8);
  cairo_line_to(cr, p.x0 + 40, y + 8);
  plot::set_colour(cr, colour::kInk);
  cairo_set_line_width(cr, 2.6);
  cairo_stroke(cr);
  plot::draw_text(cr, p.x0 + 50, y + 8, "simulated (closed loop)", body, Align::Left, VAlign::Middle);
  y += 26;
  cairo_move_to(cr, p.x0, y + 8);
  cairo_line_to(cr, p.x0 + 40, y + 8);
  cairo_set_line_width(cr, 2.0);
  plot::stroke_dashed(cr, 7, 5);
  plot::draw_text(cr, p.x0 + 50, y + 8, "recorded (the segment F_1, F_2 cover)", body, Align::Left, VAlign::Middle);
  y += 26;
  plot::draw_marker(cr, plot::Marker::Start, p.x0 + 20, y + 8, 6, colour::kInk);
  plot::draw_text(cr, p.x0 + 50, y + 8, "simulated start, numbered as below", body, Align::Left, VAlign::Middle);
  y += 40;
  for (std::size_t i = 0; i < flights.size(); ++i) {
    const OutlierFlight& f = flights[i];
    cairo_rectangle(cr, p.x0, y, 16, 16);
    plot::set_colour(cr, flight_colour(i));
    cairo_fill(cr);
    plot::draw_text(cr, p.x0 + 24, y + 8, std::to_string(i + 1) + ". " + f.id + "  " + f.type + " " + f.role, head,
                    Align::Left, VAlign::Middle);
    y += 26;
    plot::draw_text(cr, p.x0 + 24, y, "F_s " + plot::grouped(f.fs_kg) + " kg, recorded mean " + plot::grouped(f.mean_kg) +
                                          " kg, saving " + pct(f.saving_pct),
                    body, Align::Left, VAlign::Top);
    y += 20;
    plot::draw_text(cr, p.x0 + 24, y, f.outcome, muted, Align::Left, VAlign::Top);
    y += 20;
    for (const std::string& line : wrap(cr, f.reason, body, p.width() - 60)) {
      plot::draw_text(cr, p.x0 + 24, y, line, body, Align::Left, VAlign::Top);
      y += 19;
    }
    y += 16;
  }
}

} // namespace

void render_outliers(const Airport& airport, const std::vector<OutlierFlight>& flights, const std::string& title,
                     const std::string& subtitle, const std::string& base, int width_px, int height_px) {
  Map m;
  const double top = 100, bottom = 70, left = 90, panel_w = 560;
  const double side = std::min(width_px - left - panel_w - 40, height_px - top - bottom);
  m.px = {left, top, left + side, top + side};
  double reach = airport.tma_radius_m * 1.06;
  for (const OutlierFlight& f : flights) {
    for (const auto* pts : {&f.recorded_m, &f.simulated_m}) {
      for (const Point& p : *pts) reach = std::max({reach, 1.02 * std::fabs(p.x), 1.02 * std::fabs(p.y)});
    }
  }
  m.half_m = reach;
  m.px_per_m = side / (2 * reach);
  const double tick_m = 1000.0 * plot::nice_step(2 * reach / 1000.0, 7);
  const plot::Box panel{m.px.x1 + 30, top, static_cast<double>(width_px) - 20, m.px.y1};
  ChartFrame frame;
  frame.px = m.px;
  plot::write_png_and_svg(base, width_px, height_px, [&](cairo_t* cr) {
    plot::set_colour(cr, colour::kPage);
    cairo_paint(cr);
    draw_chart_title(cr, frame, title, subtitle);
    cairo_save(cr);
    cairo_rectangle(cr, m.px.x0, m.px.y0, m.px.width(), m.px.height());
    cairo_clip(cr);
    draw_map_base(cr, m, airport, tick_m);
    draw_flights(cr, m, flights);
    cairo_restore(cr);
    draw_axes(cr, m, tick_m);
    draw_panel(cr, panel, flights);
  });
}

} // namespace tma::study
