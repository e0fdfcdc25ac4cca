#include "profile_view.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "axis_ticks.hpp"
#include "canvas.hpp"
#include "label_placer.hpp"
#include "markers.hpp"
#include "plot_text.hpp"
#include "track_geometry.hpp"

namespace tma::plot {

namespace {

double ft(double m) { return m / kFtToM; }
double kt(double mps) { return mps / kKtToMps; }

/// A horizontal limit line across a panel, labelled at its right end.
struct Reference {
  double value;  ///< ft or kt
  std::string label;
};

/// Draws a panel's frame, grid, ticks and limit lines; returns the boxes of the limit lines'
/// labels, for the aircraft labels to keep clear of. A limit's label goes at the end of its
/// line (right or left) that fewer of the `curves`' points come near.
std::vector<Box> draw_panel(cairo_t* cr, const ProfileLayout& L, const ProfilePanel& p, const std::string& y_title,
                            bool time_labels, const std::vector<Reference>& refs, const std::vector<Point>& curves) {
  std::vector<Box> taken;
  const double u = L.ui;
  const Box& b = p.px;
  cairo_rectangle(cr, b.x0, b.y0, b.width(), b.height());
  set_colour(cr, colour::kPage);
  cairo_fill(cr);
  set_colour(cr, colour::kGrid);
  cairo_set_line_width(cr, 1.0 * u);
  for (const double v : ticks_between(p.lo, p.hi, p.step)) {
    cairo_move_to(cr, b.x0, p.y(v));
    cairo_line_to(cr, b.x1, p.y(v));
  }
  for (const double t : ticks_between(0, L.t_max_min, L.t_step_min)) {
    cairo_move_to(cr, L.x(t * 60), b.y0);
    cairo_line_to(cr, L.x(t * 60), b.y1);
  }
  cairo_stroke(cr);
  for (const Reference& r : refs) {
    const double margin = 0.03 * (p.hi - p.lo);  // a line on the frame would hide in it
    if (r.value <= p.lo + margin || r.value >= p.hi - margin) continue;
    cairo_move_to(cr, b.x0, p.y(r.value));
    cairo_line_to(cr, b.x1, p.y(r.value));
    set_colour(cr, colour::kReference);
    cairo_set_line_width(cr, 1.3 * u);
    stroke_dashed(cr, 7 * u, 4 * u);
    const TextStyle style{12 * u, false, colour::kMutedInk, 2.5 * u};
    const TextSize sz = measure_text(cr, r.label, style);
    const double y = p.y(r.value) - 3 * u;
    const Box right{b.x1 - 6 * u - sz.width, y - sz.height, b.x1 - 6 * u, y};
    const Box left{b.x0 + 6 * u, y - sz.height, b.x0 + 6 * u + sz.width, y};
    auto near = [&](const Box& box) {
      return std::count_if(curves.begin(), curves.end(), [&](const Point& q) { return box.grown(3 * u).contains(q); });
    };
    const Box at = near(left) < near(right) ? left : right;
    draw_text(cr, at.x0, at.y0, r.label, style, Align::Left, VAlign::Top);
    taken.push_back(at);
  }
  set_colour(cr, colour::kInk);
  cairo_set_line_width(cr, 1.2 * u);
  cairo_rectangle(cr, b.x0, b.y0, b.width(), b.height());
  cairo_stroke(cr);
  const TextStyle tick{13 * u, false, colour::kInk, 0};
  for (const double v : ticks_between(p.lo, p.hi, p.step)) {
    cairo_move_to(cr, b.x0, p.y(v));
    cairo_line_to(cr, b.x0 - 6 * u, p.y(v));
    cairo_stroke(cr);
    draw_text(cr, b.x0 - 9 * u, p.y(v), tick_label(v, p.step), tick, Align::Right, VAlign::Middle);
  }
  for (const double t : ticks_between(0, L.t_max_min, L.t_step_min)) {
    cairo_move_to(cr, L.x(t * 60), b.y1);
    cairo_line_to(cr, L.x(t * 60), b.y1 + 6 * u);
    cairo_stroke(cr);
    if (time_labels) draw_text(cr, L.x(t * 60), b.y1 + 9 * u, tick_label(t, L.t_step_min), tick, Align::Centre, VAlign::Top);
  }
  draw_vertical_text(cr, b.x0 - 68 * u, (b.y0 + b.y1) / 2, y_title, {14 * u, false, colour::kInk, 0});
  return taken;
}

/// Every curve's pixels in a panel, densely.
template <typename Value>
std::vector<Point> curve_points(const PlotInput& in, const ProfileLayout& L, const ProfilePanel& p, Value value) {
  std::vector<Point> all;
  for (const Track& t : in.tracks) {
    std::vector<Point> px;
    for (const TrajectoryRow& r : t.rows) px.push_back({L.x(r.time_s), p.y(value(r))});
    const std::vector<Point> dense = densify(px, 3 * L.ui);
    all.insert(all.end(), dense.begin(), dense.end());
  }
  return all;
}

/// Each aircraft's curve in one panel; `value` maps a row to the panel's unit.
template <typename Value>
void draw_curves(cairo_t* cr, const PlotInput& in, const ProfileLayout& L, const ProfilePanel& p,
                 const std::vector<Point>& curves, const std::vector<Box>& keep_clear, Value value) {
  const double u = L.ui;
  cairo_save(cr);
  cairo_rectangle(cr, p.px.x0, p.px.y0, p.px.width(), p.px.height());
  cairo_clip(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (const Role role : {Role::Departure, Role::Arrival}) {
    for (const Track& t : in.tracks) {
      if (t.role != role) continue;
      cairo_new_path(cr);
      for (const TrajectoryRow& r : t.rows) cairo_line_to(cr, L.x(r.time_s), p.y(value(r)));
      set_colour(cr, role_colour(t.role));
      cairo_set_line_width(cr, 1.9 * u);
      cairo_stroke(cr);
    }
  }
  cairo_restore(cr);
  for (const Track& t : in.tracks) {  // not clipped: an entry at time 0 sits on the frame
    const TrajectoryRow& a = t.rows.front();
    const TrajectoryRow& b = t.rows.back();
    draw_marker(cr, Marker::Start, L.x(a.time_s), p.y(value(a)), 4.2 * u, role_colour(t.role));
    draw_marker(cr, end_marker(t.outcome), L.x(b.time_s), p.y(value(b)), 4.2 * u, role_colour(t.role));
  }

  LabelPlacer placer(p.px.grown(-3 * u));
  for (const Box& b : keep_clear) placer.forbid(b);
  placer.avoid_points(curves);
  for (const Track& t : in.tracks) {
    const TextStyle style{11.5 * u, true, role_colour(t.role), 2.4 * u};
    const TextSize sz = measure_text(cr, t.id, style);
    const TrajectoryRow& b = t.rows.back();
    const Point end{L.x(b.time_s), p.y(value(b))};
    const Box box = placer.place(end, sz.width, sz.height, {1, 0}, 60 * u);
    const Point near = box.nearest(end);
    if (std::hypot(near.x - end.x, near.y - end.y) > 8 * u) {  // a leader line
      cairo_move_to(cr, end.x, end.y);
      cairo_line_to(cr, near.x, near.y);
      set_colour(cr, role_colour(t.role), 0.7);
      cairo_set_line_width(cr, 1.0 * u);
      cairo_stroke(cr);
    }
    draw_text(cr, box.x0, box.y0, t.id, style, Align::Left, VAlign::Top);
  }
}

void draw_legend(cairo_t* cr, const PlotInput& in, const ProfileLayout& L, double right, double y) {
  const double u = L.ui;
  const TextStyle text{13 * u, false, colour::kInk, 0};
  struct Item {
    std::string label;
    Rgb colour;
    bool line;
    Marker marker;
  };
  std::vector<Item> items;
  for (const Role role : {Role::Arrival, Role::Departure}) {
    if (std::any_of(in.tracks.begin(), in.tracks.end(), [&](const Track& t) { return t.role == role; })) {
      items.push_back({role == Role::Arrival ? "arrival" : "departure", role_colour(role), true, Marker::Start});
    }
  }
  items.push_back({marker_label(Marker::Start), colour::kInk, false, Marker::Start});
  for (const Outcome o : {Outcome::Landed, Outcome::Exited, Outcome::Flying, Outcome::Failed}) {
    const bool any = std::any_of(in.tracks.begin(), in.tracks.end(), [&](const Track& t) { return t.outcome == o; });
    if (any) items.push_back({outcome_name(o), colour::kInk, false, end_marker(o)});
  }
  double x = right;
  for (auto it = items.rbegin(); it != items.rend(); ++it) {
    const double w = measure_text(cr, it->label, text).width;
    x -= w;
    draw_text(cr, x, y, it->label, text, Align::Left, VAlign::Middle);
    x -= 8 * u;
    if (it->line) {
      cairo_move_to(cr, x - 26 * u, y);
      cairo_line_to(cr, x, y);
      set_colour(cr, it->colour);
      cairo_set_line_width(cr, 2.4 * u);
      cairo_stroke(cr);
      x -= 26 * u;
    } else {
      draw_marker(cr, it->marker, x - 6 * u, y, 4.5 * u, it->colour);
      x -= 12 * u;
    }
    x -= 20 * u;
  }
}

}  // namespace

Point ProfileLayout::height_point(double t_s, double z_m) const { return {x(t_s), height.y(ft(z_m))}; }
Point ProfileLayout::speed_point(double t_s, double tas_mps) const { return {x(t_s), speed.y(kt(tas_mps))}; }

ProfileLayout profile_layout(const PlotInput& in, int width_px, int height_px) {
  ProfileLayout L;
  const double w = width_px, h = height_px;
  L.ui = std::clamp(std::min(w, h) / 1100.0, 0.45, 4.0);
  const double u = L.ui;
  const double top = 100 * u, bottom = 70 * u, left = 100 * u, right = 28 * u, gap = 28 * u;
  const double panel_h = (h - top - bottom - gap) / 2;
  if (panel_h < 60 || w - left - right < 100) {
    throw std::invalid_argument("a profile of " + std::to_string(width_px) + " x " + std::to_string(height_px) +
                                " px leaves no room for the panels");
  }
  double t_max = 0, z_max = 0, v_min = std::numeric_limits<double>::infinity(), v_max = 0;
  for (const Track& t : in.tracks) {
    for (const TrajectoryRow& r : t.rows) {
      t_max = std::max(t_max, r.time_s / 60.0);
      z_max = std::max(z_max, ft(r.state.z_m));
      v_min = std::min(v_min, kt(r.state.tas_mps));
      v_max = std::max(v_max, kt(r.state.tas_mps));
    }
  }
  L.t_step_min = nice_step(std::max(t_max, 1.0), 12);
  L.t_max_min = round_up(std::max(t_max, 1.0) * 1.04, L.t_step_min);
  L.height.step = nice_step(std::max(z_max, 1000.0), 6);
  L.height.lo = 0;
  L.height.hi = round_up(std::max(z_max, 1000.0) * 1.05, L.height.step);
  L.speed.step = nice_step(std::max(v_max - v_min, 50.0) + 40.0, 6);
  L.speed.lo = std::max(0.0, std::floor((v_min - 15.0) / L.speed.step) * L.speed.step);
  L.speed.hi = round_up(v_max + 15.0, L.speed.step);
  L.height.px = {left, top, w - right, top + panel_h};
  L.speed.px = {left, top + panel_h + gap, w - right, top + 2 * panel_h + gap};
  return L;
}

void draw_profile(cairo_t* cr, const PlotInput& in, const ProfileLayout& L) {
  const double u = L.ui;
  set_colour(cr, colour::kPage);
  cairo_paint(cr);
  const double x0 = L.height.px.x0;
  draw_text(cr, x0, 16 * u, in.scenario_name + " \u2014 height and airspeed", {26 * u, true, colour::kInk, 0},
            Align::Left, VAlign::Top);
  const output::RunInfo& r = in.results.info;
  std::string sub = "airport " + in.airport.name + " \u00b7 solver " + r.solver + " (L " + grouped(r.particles) +
                    ", J_max " + std::to_string(r.iterations) + ", seed " + std::to_string(r.seed) + ") \u00b7 " +
                    std::to_string(in.tracks.size()) + " aircraft";
  if (in.independent) sub += ", each flown alone from time 0";
  draw_text(cr, x0, 52 * u, sub, {15 * u, false, colour::kMutedInk, 0}, Align::Left, VAlign::Top);
  draw_legend(cr, in, L, L.height.px.x1, 84 * u);

  const EnvelopeLimits& lim = in.model.envelope;
  const LandingEnvelope& env = in.model.landing;
  const std::vector<Reference> height_refs = {
      {ft(lim.z_min_m), "floor " + fixed(lim.z_min_m, 0) + " m (" + grouped(ft(lim.z_min_m)) + " ft)"},
      {ft(lim.low_altitude_ceiling_m), grouped(ft(lim.low_altitude_ceiling_m)) + " ft"}};
  std::vector<Reference> speed_refs = {
      {kt(env.tas_max_mps), "landing envelope \u2264 " + fixed(kt(env.tas_max_mps), 0) + " kt"},
      {kt(lim.tas_min_mps), "minimum " + fixed(kt(lim.tas_min_mps), 0) + " kt"},
      {kt(lim.tas_max_mps), "maximum " + fixed(kt(lim.tas_max_mps), 0) + " kt"}};
  if (lim.low_altitude_speed_limit) {
    speed_refs.push_back({kt(lim.low_altitude_tas_max_mps), fixed(kt(lim.low_altitude_tas_max_mps), 0) + " kt below " +
                                                                grouped(ft(lim.low_altitude_ceiling_m)) + " ft"});
  }
  auto height = [](const TrajectoryRow& row) { return ft(row.state.z_m); };
  auto speed = [](const TrajectoryRow& row) { return kt(row.state.tas_mps); };
  const std::vector<Point> height_px = curve_points(in, L, L.height, height);
  const std::vector<Point> speed_px = curve_points(in, L, L.speed, speed);
  const std::vector<Box> height_taken =
      draw_panel(cr, L, L.height, "height above the field (ft)", false, height_refs, height_px);
  const std::vector<Box> speed_taken = draw_panel(cr, L, L.speed, "true airspeed (kt)", true, speed_refs, speed_px);
  draw_curves(cr, in, L, L.height, height_px, height_taken, height);
  draw_curves(cr, in, L, L.speed, speed_px, speed_taken, speed);
  draw_text(cr, (L.speed.px.x0 + L.speed.px.x1) / 2, L.speed.px.y1 + 34 * u,
            in.independent ? "time since the aircraft's entry (min)" : "run time (min)", {14 * u, false, colour::kInk, 0},
            Align::Centre, VAlign::Top);
}

void render_profile(const PlotInput& in, const std::string& base, int width_px, int height_px) {
  const ProfileLayout layout = profile_layout(in, width_px, height_px);
  write_png_and_svg(base, width_px, height_px, [&](cairo_t* cr) { draw_profile(cr, in, layout); });
}

} // namespace tma::plot
