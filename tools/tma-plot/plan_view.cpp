#include "plan_view.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "axis_ticks.hpp"
#include "canvas.hpp"
#include "markers.hpp"
#include "plan_labels.hpp"
#include "plan_panel.hpp"
#include "plan_shapes.hpp"
#include "plot_text.hpp"
#include "track_geometry.hpp"

namespace tma::plot {

namespace {

constexpr double kTwoPi = 6.283185307179586;

void path_through(cairo_t* cr, const PlanLayout& L, const std::vector<Point>& world) {
  cairo_new_path(cr);
  for (const Point& w : world) {
    const Point p = L.to_px(w.x, w.y);
    cairo_line_to(cr, p.x, p.y);
  }
}

void clip_to_tma(cairo_t* cr, const PlotInput& in, const PlanLayout& L) {
  const Point c = L.to_px(0, 0);
  cairo_new_path(cr);
  cairo_arc(cr, c.x, c.y, in.airport.tma_radius_m * L.px_per_m, 0, kTwoPi);
  cairo_clip(cr);
}

void draw_title(cairo_t* cr, const PlotInput& in, const PlanLayout& L) {
  const double u = L.ui;
  const double x = L.map_px.x0;
  draw_text(cr, x, 16 * u, in.scenario_name + " \u2014 plan view", {26 * u, true, colour::kInk, 0}, Align::Left,
            VAlign::Top);
  const output::RunInfo& r = in.results.info;
  std::string sub = "airport " + in.airport.name + " \u00b7 arrivals runway " + in.airport.arrival_runway +
                    ", departures runway " + in.airport.departure_runway + " \u00b7 solver " + r.solver + " (" +
                    r.backend + ", L " + grouped(r.particles) + ", J_max " + std::to_string(r.iterations) + ", seed " +
                    std::to_string(r.seed) + ")";
  if (in.independent) sub += " \u00b7 each aircraft flown alone";
  draw_text(cr, x, 52 * u, sub, {15 * u, false, colour::kMutedInk, 0}, Align::Left, VAlign::Top);
}

void draw_background(cairo_t* cr, const PlotInput& in, const PlanLayout& L, double tick_m) {
  const Box& m = L.map_px;
  cairo_rectangle(cr, m.x0, m.y0, m.width(), m.height());
  set_colour(cr, colour::kOutside);
  cairo_fill(cr);
  const Point c = L.to_px(0, 0);
  cairo_arc(cr, c.x, c.y, in.airport.tma_radius_m * L.px_per_m, 0, kTwoPi);
  set_colour(cr, colour::kPage);
  cairo_fill(cr);
  cairo_set_line_width(cr, 1.0 * L.ui);
  set_colour(cr, colour::kGrid);
  for (const double v : ticks_between(-L.half_span_m, L.half_span_m, tick_m)) {
    const Point a = L.to_px(v, -L.half_span_m), b = L.to_px(v, L.half_span_m);
    cairo_move_to(cr, a.x, a.y);
    cairo_line_to(cr, b.x, b.y);
    const Point e = L.to_px(-L.half_span_m, v), w = L.to_px(L.half_span_m, v);
    cairo_move_to(cr, e.x, e.y);
    cairo_line_to(cr, w.x, w.y);
  }
  cairo_stroke(cr);
}

/// A small open arrowhead at `at` pointing along `dir` (unit, pixels).
void arrowhead(cairo_t* cr, Point at, Point dir, double size) {
  const Point n{-dir.y, dir.x};
  cairo_move_to(cr, at.x - size * dir.x + 0.6 * size * n.x, at.y - size * dir.y + 0.6 * size * n.y);
  cairo_line_to(cr, at.x, at.y);
  cairo_line_to(cr, at.x - size * dir.x - 0.6 * size * n.x, at.y - size * dir.y - 0.6 * size * n.y);
}

void draw_streamlines(cairo_t* cr, const PlotInput& in, const PlanLayout& L) {
  const auto& lines = in.flow.lines;
  cairo_save(cr);
  clip_to_tma(cr, in, L);
  set_colour(cr, colour::kFlow);
  cairo_set_line_width(cr, 1.1 * L.ui);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  const double arrow_every_m = in.airport.tma_radius_m / 4;
  for (const auto& line : lines) {
    path_through(cr, L, line);
    cairo_stroke(cr);
    double since = 0.5 * arrow_every_m;
    for (std::size_t i = 1; i < line.size(); ++i) {
      since += std::hypot(line[i].x - line[i - 1].x, line[i].y - line[i - 1].y);
      if (since < arrow_every_m) continue;
      since = 0;
      const Point a = L.to_px(line[i - 1].x, line[i - 1].y), b = L.to_px(line[i].x, line[i].y);
      const double len = std::hypot(b.x - a.x, b.y - a.y);
      if (len <= 0) continue;
      arrowhead(cr, b, {(b.x - a.x) / len, (b.y - a.y) / len}, 5.5 * L.ui);
      cairo_stroke(cr);
    }
  }
  cairo_restore(cr);
}

void draw_envelope(cairo_t* cr, const PlotInput& in, const PlanLayout& L) {
  path_through(cr, L, envelope_outline(in));
  cairo_close_path(cr);
  set_colour(cr, colour::kEnvelope, 0.16);
  cairo_fill_preserve(cr);
  set_colour(cr, colour::kEnvelope, 0.9);
  cairo_set_line_width(cr, 1.6 * L.ui);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_stroke(cr);
}

void draw_runways(cairo_t* cr, const PlotInput& in, const PlanLayout& L) {
  const double width = std::max(45.0 * L.px_per_m, 6.0 * L.ui);  // a 45 m strip, visible at any scale
  for (const Runway& r : in.airport.runways) {
    const RunwayEnds e = runway_ends(r, L);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    cairo_move_to(cr, e.threshold.x, e.threshold.y);
    cairo_line_to(cr, e.far_end.x, e.far_end.y);
    set_colour(cr, colour::kRunway);
    cairo_set_line_width(cr, width);
    cairo_stroke(cr);
    // Threshold bar across the landing end.
    const double len = std::hypot(e.far_end.x - e.threshold.x, e.far_end.y - e.threshold.y);
    if (len <= 0) continue;
    const Point n{-(e.far_end.y - e.threshold.y) / len, (e.far_end.x - e.threshold.x) / len};
    cairo_move_to(cr, e.threshold.x + n.x * width, e.threshold.y + n.y * width);
    cairo_line_to(cr, e.threshold.x - n.x * width, e.threshold.y - n.y * width);
    cairo_set_line_width(cr, 1.6 * L.ui);
    cairo_stroke(cr);
  }
}

void draw_tma_boundary(cairo_t* cr, const PlotInput& in, const PlanLayout& L) {
  const Point c = L.to_px(0, 0);
  const double r = in.airport.tma_radius_m * L.px_per_m;
  cairo_new_path(cr);
  cairo_arc(cr, c.x, c.y, r, 0, kTwoPi);
  set_colour(cr, colour::kTma);
  cairo_set_line_width(cr, 2.0 * L.ui);
  stroke_dashed(cr, 10 * L.ui, 5 * L.ui);
}

/// Where each departure should leave: an arrowhead on the boundary at its desired bearing,
/// pointing out.
void draw_exit_bearings(cairo_t* cr, const PlotInput& in, const PlanLayout& L) {
  const double r = in.airport.tma_radius_m;
  for (const ScenarioAircraft& a : in.aircraft) {
    if (a.role != Role::Departure) continue;
    const double c = std::cos(a.desired_bearing_rad), s = std::sin(a.desired_bearing_rad);
    const Point base = L.to_px(r * c, r * s);
    const Point dir{c, -s};  // pixels, y down
    const Point n{-dir.y, dir.x};
    const double k = 7 * L.ui;
    cairo_move_to(cr, base.x + dir.x * 1.6 * k, base.y + dir.y * 1.6 * k);
    cairo_line_to(cr, base.x + n.x * 0.7 * k, base.y + n.y * 0.7 * k);
    cairo_line_to(cr, base.x - n.x * 0.7 * k, base.y - n.y * 0.7 * k);
    cairo_close_path(cr);
    set_colour(cr, colour::kDeparture, 0.55);
    cairo_fill(cr);
  }
}

void draw_tracks(cairo_t* cr, const PlotInput& in, const PlanLayout& L) {
  const double u = L.ui;
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  // Departures first: arrivals are what the picture is mostly about.
  for (const Role role : {Role::Departure, Role::Arrival}) {
    for (const Track& t : in.tracks) {
      if (t.role != role) continue;
      cairo_new_path(cr);
      for (const TrajectoryRow& r : t.rows) {
        const Point p = L.to_px(r.state.x_m, r.state.y_m);
        cairo_line_to(cr, p.x, p.y);
      }
      set_colour(cr, role_colour(t.role));
      cairo_set_line_width(cr, 2.4 * u);
      cairo_stroke(cr);
    }
  }
  for (const Track& t : in.tracks) {
    for (const TrajectoryRow& r : t.rows) {
      if (!r.infeasible_plan) continue;
      const Point p = L.to_px(r.state.x_m, r.state.y_m);
      cairo_new_path(cr);
      cairo_arc(cr, p.x, p.y, 5.0 * u, 0, kTwoPi);
      set_colour(cr, colour::kFailure, 0.85);
      cairo_set_line_width(cr, 1.3 * u);
      cairo_stroke(cr);
    }
    for (const MinuteMark& m : minute_marks(t)) {
      const Point p = L.to_px(m.x_m, m.y_m);
      draw_marker(cr, Marker::Minute, p.x, p.y, 3.4 * u, role_colour(t.role));
    }
  }
  for (const Track& t : in.tracks) {
    const Point a = L.to_px(t.rows.front().state.x_m, t.rows.front().state.y_m);
    const Point b = L.to_px(t.rows.back().state.x_m, t.rows.back().state.y_m);
    draw_marker(cr, Marker::Start, a.x, a.y, 5.0 * u, role_colour(t.role));
    draw_marker(cr, end_marker(t.outcome), b.x, b.y, 5.0 * u, role_colour(t.role));
  }
}

/// Tick labels and titles around the map, and its frame.
void draw_axes(cairo_t* cr, const PlanLayout& L, double tick_m) {
  const double u = L.ui;
  const Box& m = L.map_px;
  cairo_rectangle(cr, m.x0, m.y0, m.width(), m.height());
  set_colour(cr, colour::kInk);
  cairo_set_line_width(cr, 1.2 * u);
  cairo_stroke(cr);
  const TextStyle tick{13 * u, false, colour::kInk, 0};
  for (const double v : ticks_between(-L.half_span_m, L.half_span_m, tick_m)) {
    const std::string label = tick_label(v / 1000.0, tick_m / 1000.0);
    const Point px = L.to_px(v, 0);
    cairo_move_to(cr, px.x, m.y1);
    cairo_line_to(cr, px.x, m.y1 + 6 * u);
    cairo_stroke(cr);
    draw_text(cr, px.x, m.y1 + 9 * u, label, tick, Align::Centre, VAlign::Top);
    const Point py = L.to_px(0, v);
    cairo_move_to(cr, m.x0, py.y);
    cairo_line_to(cr, m.x0 - 6 * u, py.y);
    cairo_stroke(cr);
    draw_text(cr, m.x0 - 9 * u, py.y, label, tick, Align::Right, VAlign::Middle);
  }
  const TextStyle title{14 * u, false, colour::kInk, 0};
  draw_text(cr, (m.x0 + m.x1) / 2, m.y1 + 32 * u, "east of the reference point (km)", title, Align::Centre,
            VAlign::Top);
  draw_vertical_text(cr, m.x0 - 56 * u, (m.y0 + m.y1) / 2, "north of the reference point (km)", title);
}

/// A north arrow in the map's top-right corner; returns the box it takes.
Box draw_north_arrow(cairo_t* cr, const PlanLayout& L) {
  const double u = L.ui;
  const double x = L.map_px.x1 - 34 * u, y = L.map_px.y0 + 20 * u;
  const double h = 40 * u;
  cairo_move_to(cr, x, y + 12 * u);
  cairo_line_to(cr, x + 9 * u, y + 12 * u + h);
  cairo_line_to(cr, x, y + 12 * u + 0.72 * h);
  cairo_close_path(cr);
  set_colour(cr, colour::kInk);
  cairo_fill(cr);
  cairo_move_to(cr, x, y + 12 * u);
  cairo_line_to(cr, x - 9 * u, y + 12 * u + h);
  cairo_line_to(cr, x, y + 12 * u + 0.72 * h);
  cairo_close_path(cr);
  cairo_set_line_width(cr, 1.2 * u);
  cairo_stroke(cr);
  draw_text(cr, x, y + 8 * u, "N", {15 * u, true, colour::kInk, 0}, Align::Centre, VAlign::Bottom);
  return {x - 16 * u, y - 12 * u, x + 16 * u, y + 14 * u + h};
}

/// A scale bar in km with an NM bar under it, in the map's bottom-left corner; returns the
/// box it takes.
Box draw_scale_bar(cairo_t* cr, const PlanLayout& L) {
  const double u = L.ui;
  const double km = nice_floor(0.2 * 2 * L.half_span_m / 1000.0);
  const double x0 = L.map_px.x0 + 22 * u, y0 = L.map_px.y1 - 62 * u;
  const double bar_h = 6 * u;
  const TextStyle small{12 * u, false, colour::kInk, 0};
  cairo_set_line_width(cr, 1.0 * u);
  for (int i = 0; i < 4; ++i) {  // four alternating quarters
    const double a = x0 + i * km * 250.0 * L.px_per_m;
    cairo_rectangle(cr, a, y0, km * 250.0 * L.px_per_m, bar_h);
    set_colour(cr, i % 2 == 0 ? colour::kInk : colour::kPage);
    cairo_fill_preserve(cr);
    set_colour(cr, colour::kInk);
    cairo_stroke(cr);
  }
  const double x1 = x0 + km * 1000.0 * L.px_per_m;
  draw_text(cr, x0, y0 - 4 * u, "0", small, Align::Centre, VAlign::Bottom);
  draw_text(cr, (x0 + x1) / 2, y0 - 4 * u, tick_label(km / 2, km / 2), small, Align::Centre, VAlign::Bottom);
  draw_text(cr, x1, y0 - 4 * u, tick_label(km, km / 2) + " km", small, Align::Left, VAlign::Bottom);
  const double nm = nice_floor(km * 1000.0 / kNmToM);
  const double n1 = x0 + nm * kNmToM * L.px_per_m;
  const double yn = y0 + bar_h + 12 * u;
  cairo_move_to(cr, x0, yn - 4 * u);
  cairo_line_to(cr, x0, yn);
  cairo_line_to(cr, n1, yn);
  cairo_line_to(cr, n1, yn - 4 * u);
  cairo_set_line_width(cr, 1.6 * u);
  cairo_stroke(cr);
  draw_text(cr, n1 + 4 * u, yn, tick_label(nm, nm) + " NM", small, Align::Left, VAlign::Middle);
  return {x0 - 10 * u, y0 - 22 * u, std::max(x1, n1) + 56 * u, yn + 12 * u};
}

}  // namespace

PlanLayout plan_layout(const PlotInput& in, int width_px, int height_px) {
  PlanLayout L;
  const double w = width_px, h = height_px;
  L.ui = std::clamp(std::min(w, h) / 1300.0, 0.45, 4.0);
  const double top = 92 * L.ui, bottom = 66 * L.ui, left = 84 * L.ui, gap = 28 * L.ui, panel = 330 * L.ui;
  const double side = std::min(w - left - gap - panel - 16 * L.ui, h - top - bottom);
  if (side < 100) {
    throw std::invalid_argument("a plan view of " + std::to_string(width_px) + " x " + std::to_string(height_px) +
                                " px leaves no room for the map");
  }
  L.map_px = {left, top, left + side, top + side};
  L.panel_px = {L.map_px.x1 + gap, top, w - 16 * L.ui, top + side};
  double reach = in.airport.tma_radius_m * 1.06;
  for (const Track& t : in.tracks) {
    for (const TrajectoryRow& r : t.rows) {
      reach = std::max({reach, 1.02 * std::fabs(static_cast<double>(r.state.x_m)),
                        1.02 * std::fabs(static_cast<double>(r.state.y_m))});
    }
  }
  L.half_span_m = reach;
  L.px_per_m = side / (2 * reach);
  return L;
}

void draw_plan(cairo_t* cr, const PlotInput& in, const PlanLayout& L) {
  set_colour(cr, colour::kPage);
  cairo_paint(cr);
  const double tick_m = 1000.0 * nice_step(2 * L.half_span_m / 1000.0, 7);
  draw_title(cr, in, L);
  cairo_save(cr);
  cairo_rectangle(cr, L.map_px.x0, L.map_px.y0, L.map_px.width(), L.map_px.height());
  cairo_clip(cr);
  draw_background(cr, in, L, tick_m);
  draw_streamlines(cr, in, L);
  draw_envelope(cr, in, L);
  draw_tma_boundary(cr, in, L);
  draw_exit_bearings(cr, in, L);
  draw_runways(cr, in, L);
  draw_tracks(cr, in, L);
  const Box north = draw_north_arrow(cr, L);
  const Box scale = draw_scale_bar(cr, L);
  draw_plan_labels(cr, in, L, {north, scale});
  cairo_restore(cr);
  draw_axes(cr, L, tick_m);
  draw_plan_panel(cr, in, L.panel_px, L.ui);
}

void render_plan(const PlotInput& in, const std::string& base, int width_px, int height_px) {
  const PlanLayout layout = plan_layout(in, width_px, height_px);
  write_png_and_svg(base, width_px, height_px, [&](cairo_t* cr) { draw_plan(cr, in, layout); });
}

} // namespace tma::plot
