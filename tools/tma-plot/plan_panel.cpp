#include "plan_panel.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <set>

#include "canvas.hpp"
#include "markers.hpp"
#include "plot_text.hpp"

namespace tma::plot {

namespace {

/// Writes the panel top to bottom.
class PanelWriter {
 public:
  PanelWriter(cairo_t* cr, const Box& panel, double ui) : cr_(cr), box_(panel), u_(ui), y_(panel.y0 + 6 * ui) {}

  void heading(const std::string& text) {
    y_ += 10 * u_;
    draw_text(cr_, box_.x0, y_, text, {15 * u_, true, colour::kInk, 0}, Align::Left, VAlign::Top);
    y_ += 22 * u_;
    cairo_move_to(cr_, box_.x0, y_);
    cairo_line_to(cr_, box_.x1, y_);
    set_colour(cr_, colour::kGrid);
    cairo_set_line_width(cr_, 1.0 * u_);
    cairo_stroke(cr_);
    y_ += 8 * u_;
  }

  /// A legend row: a symbol drawn by `glyph` in a 34 px box at the left, then the text.
  void item(const std::string& text, const std::function<void(double x0, double y, double x1)>& glyph) {
    const double row = 22 * u_;
    glyph(box_.x0 + 2 * u_, y_ + row / 2, box_.x0 + 34 * u_);
    draw_text(cr_, box_.x0 + 44 * u_, y_ + row / 2, text, {13 * u_, false, colour::kInk, 0}, Align::Left,
              VAlign::Middle);
    y_ += row;
  }

  /// A line of text, muted or not.
  void line(const std::string& text, bool muted = false) {
    draw_text(cr_, box_.x0, y_, text, {13 * u_, false, muted ? colour::kMutedInk : colour::kInk, 0}, Align::Left,
              VAlign::Top);
    y_ += 19 * u_;
  }

 private:
  cairo_t* cr_;
  Box box_;
  double u_;
  double y_;
};

std::string kt(double mps) { return fixed(mps / kKtToMps, 0) + " kt"; }
std::string deg(double rad, int decimals) { return fixed(rad * kRadToDeg, decimals) + "\u00b0"; }

}  // namespace

void draw_plan_panel(cairo_t* cr, const PlotInput& in, const Box& panel, double u) {
  PanelWriter w(cr, panel, u);
  auto stroke_line = [&](Rgb c, double width, double dash_on) {
    return [=](double x0, double y, double x1) {
      cairo_move_to(cr, x0, y);
      cairo_line_to(cr, x1, y);
      set_colour(cr, c);
      cairo_set_line_width(cr, width * u);
      if (dash_on > 0) stroke_dashed(cr, dash_on * u, 0.5 * dash_on * u);
      else cairo_stroke(cr);
    };
  };
  auto marker = [&](Marker m, Rgb c) {
    return [=](double x0, double y, double x1) { draw_marker(cr, m, (x0 + x1) / 2, y, 5.0 * u, c); };
  };
  bool any_arrival = false, any_departure = false, any_infeasible = false;
  std::set<Outcome> outcomes;
  for (const Track& t : in.tracks) {
    any_arrival = any_arrival || t.role == Role::Arrival;
    any_departure = any_departure || t.role == Role::Departure;
    outcomes.insert(t.outcome);
    for (const TrajectoryRow& r : t.rows) any_infeasible = any_infeasible || r.infeasible_plan;
  }

  w.heading("Legend");
  if (any_arrival) w.item("arrival track", stroke_line(colour::kArrival, 2.4, 0));
  if (any_departure) w.item("departure track", stroke_line(colour::kDeparture, 2.4, 0));
  w.item(marker_label(Marker::Minute) + std::string(" (run time)"), [&](double x0, double y, double x1) {
    if (any_arrival) draw_marker(cr, Marker::Minute, x0 + (x1 - x0) / 3, y, 3.4 * u, colour::kArrival);
    if (any_departure) draw_marker(cr, Marker::Minute, x0 + 2 * (x1 - x0) / 3, y, 3.4 * u, colour::kDeparture);
  });
  w.item("start, labelled with the id", marker(Marker::Start, colour::kInk));
  for (const Outcome o : {Outcome::Landed, Outcome::Exited, Outcome::Flying, Outcome::NotEntered, Outcome::Failed}) {
    if (outcomes.count(o) != 0 && o != Outcome::NotEntered) w.item(marker_label(end_marker(o)), marker(end_marker(o), colour::kInk));
  }
  if (any_infeasible) {
    w.item("step with no feasible plan", [&](double x0, double y, double x1) {
      cairo_new_path(cr);
      cairo_arc(cr, (x0 + x1) / 2, y, 5.0 * u, 0, 6.283185307179586);
      set_colour(cr, colour::kFailure, 0.85);
      cairo_set_line_width(cr, 1.3 * u);
      cairo_stroke(cr);
    });
  }
  w.item("arrival flow field (guidance)", [&](double x0, double y, double x1) {
    stroke_line(colour::kFlow, 1.1, 0)(x0, y, x1);
    const double x = (x0 + x1) / 2 + 4 * u, s = 5.5 * u;
    cairo_move_to(cr, x - s, y - 0.6 * s);
    cairo_line_to(cr, x, y);
    cairo_line_to(cr, x - s, y + 0.6 * s);
    cairo_stroke(cr);
  });
  w.item("landing envelope", [&](double x0, double y, double x1) {
    cairo_rectangle(cr, x0, y - 7 * u, x1 - x0, 14 * u);
    set_colour(cr, colour::kEnvelope, 0.16);
    cairo_fill_preserve(cr);
    set_colour(cr, colour::kEnvelope, 0.9);
    cairo_set_line_width(cr, 1.6 * u);
    cairo_stroke(cr);
  });
  w.item("TMA boundary", stroke_line(colour::kTma, 2.0, 10));
  w.item("runway", stroke_line(colour::kRunway, 6.0, 0));
  if (any_departure) {
    w.item("departure's exit bearing", [&](double x0, double y, double x1) {
      const double x = (x0 + x1) / 2 - 5 * u, k = 7 * u;
      cairo_move_to(cr, x + 1.6 * k, y);
      cairo_line_to(cr, x, y - 0.7 * k);
      cairo_line_to(cr, x, y + 0.7 * k);
      cairo_close_path(cr);
      set_colour(cr, colour::kDeparture, 0.55);
      cairo_fill(cr);
    });
  }

  const SimResult& r = in.results.result;
  w.heading("Run");
  int arrivals = 0, departures = 0;
  for (const AircraftResult& a : r.aircraft) (a.role == Role::Arrival ? arrivals : departures) += 1;
  w.line(std::to_string(arrivals) + " arrivals, " + std::to_string(departures) + " departures");
  w.line(std::to_string(r.landed) + " landed, " + std::to_string(r.exited) + " exited, " + std::to_string(r.failed) +
         " failed");
  w.line("fuel " + grouped(r.total_fuel_kg) + " kg in all");
  double min_sep = std::numeric_limits<double>::infinity();
  for (const AircraftResult& a : r.aircraft) min_sep = std::min(min_sep, a.min_separation_m);
  w.line(std::to_string(r.separation_losses) + " separation losses" +
         (std::isfinite(min_sep) ? ", closest " + fixed(min_sep / kNmToM, 2) + " NM" : std::string()));
  w.line(std::to_string(r.steps_run) + " steps of " + fixed(in.results.info.dt_s, 0) + " s");

  const LandingEnvelope& e = in.model.landing;
  w.heading("Landing envelope");
  w.line("within " + fixed(e.radius_m / 1000.0, 1) + " km of the threshold,");
  w.line("\u00b1" + deg(e.cone_rad, 0) + " of the axis, heading \u00b1" + deg(e.cone_rad, 0) + ",");
  w.line("glide " + deg(e.glide_rad, 1) + " \u00b1 " + deg(e.glide_tol_rad, 1) + ", TAS \u2264 " + kt(e.tas_max_mps));
  w.line("solver profile " + in.solver_name, true);

  w.heading("Guidance");
  const FlowFieldSettings& flow = in.model.flow;
  if (flow.kind == FlowKind::Intercept) {
    w.line("field lines of the intercept guidance,");
    w.line("joins the axis " + fixed(flow.join_distance_m / 1000.0, 1) + " km out, turn " +
           fixed(flow.turn_radius_m / 1000.0, 1) + " km,");
    w.line("capture within " + deg(flow.capture_cone_rad, 0) + " of the axis");
  } else {
    w.line("field lines of the arrival flow field,");
    w.line(flow.max_radius_m > 0 ? "turn radius R_max " + fixed(flow.max_radius_m / 1000.0, 1) + " km"
                                 : std::string("unbounded radius (pure SPEC E4)"));
  }
  w.line("from every 10\u00b0 of the boundary", true);
}

} // namespace tma::plot
