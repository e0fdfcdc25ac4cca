#include "plan_labels.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "canvas.hpp"
#include "label_placer.hpp"
#include "plan_shapes.hpp"
#include "plot_text.hpp"
#include "track_geometry.hpp"

namespace tma::plot {

namespace {

constexpr double kTwoPi = 6.283185307179586;

/// The boundary's name just outside the circle, at the bearing (every 15 deg, the top first)
/// where the fewest tracks pass.
void draw_tma_label(cairo_t* cr, const PlotInput& in, const PlanLayout& L, LabelPlacer& placer) {
  const std::string text = "TMA boundary, " + fixed(in.airport.tma_radius_m / 1000.0, 0) + " km";
  const TextStyle style{12.5 * L.ui, false, colour::kTma, 2.5 * L.ui};
  const TextSize sz = measure_text(cr, text, style);
  const Point c = L.to_px(0, 0);
  const double r = in.airport.tma_radius_m * L.px_per_m + 5 * L.ui;
  std::vector<Box> candidates;
  for (int k = 0; k < 24; ++k) {
    const double b = kTwoPi * k / 24;  // compass bearing
    const double dx = std::sin(b), dy = -std::cos(b);
    const double reach = std::fabs(dx) * sz.width / 2 + std::fabs(dy) * sz.height / 2;
    const Point m{c.x + dx * (r + reach), c.y + dy * (r + reach)};
    candidates.push_back({m.x - sz.width / 2, m.y - sz.height / 2, m.x + sz.width / 2, m.y + sz.height / 2});
  }
  const Box at = placer.place_best(candidates);
  draw_text(cr, at.x0, at.y0, text, style, Align::Left, VAlign::Top);
}

/// The aircraft whose tracks start at (nearly) the same pixel, labelled together.
struct StartGroup {
  Role role;
  Point anchor;
  std::vector<std::string> ids;
};

std::vector<StartGroup> start_groups(const PlotInput& in, const PlanLayout& L) {
  std::vector<StartGroup> groups;
  for (const Track& t : in.tracks) {
    const Point p = L.to_px(t.rows.front().state.x_m, t.rows.front().state.y_m);
    auto same = std::find_if(groups.begin(), groups.end(), [&](const StartGroup& g) {
      return g.role == t.role && std::hypot(g.anchor.x - p.x, g.anchor.y - p.y) < 10 * L.ui;
    });
    if (same == groups.end()) groups.push_back({t.role, p, {t.id}});
    else same->ids.push_back(t.id);
  }
  return groups;
}

/// Lines of a group's label: up to four ids a line.
std::vector<std::string> label_lines(const std::vector<std::string>& ids) {
  constexpr std::size_t kPerLine = 4;
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (i % kPerLine == 0) lines.emplace_back();
    lines.back() += (i % kPerLine == 0 ? "" : "  ") + ids[i];
  }
  return lines;
}

}  // namespace

void draw_plan_labels(cairo_t* cr, const PlotInput& in, const PlanLayout& L, const std::vector<Box>& keep_clear) {
  const double u = L.ui;
  LabelPlacer placer(L.map_px.grown(-4 * u));
  for (const Box& b : keep_clear) placer.forbid(b);
  for (const Track& t : in.tracks) {
    std::vector<Point> px;
    for (const TrajectoryRow& r : t.rows) px.push_back(L.to_px(r.state.x_m, r.state.y_m));
    placer.avoid_points(densify(px, 4 * u));
  }
  std::vector<Point> envelope_px;
  for (const Point& w : envelope_outline(in)) envelope_px.push_back(L.to_px(w.x, w.y));
  placer.avoid_points(densify(envelope_px, 4 * u));
  for (const Runway& r : in.airport.runways) {
    const RunwayEnds e = runway_ends(r, L);
    placer.avoid_points(densify({e.threshold, e.far_end}, 2 * u));
  }

  draw_tma_label(cr, in, L, placer);
  // Runway names next, beside the threshold.
  const TextStyle rwy{13 * u, true, colour::kRunway, 2.5 * u};
  for (const Runway& r : in.airport.runways) {
    const RunwayEnds e = runway_ends(r, L);
    const std::string name = "RWY " + r.name;
    const TextSize sz = measure_text(cr, name, rwy);
    const Box b = placer.place(e.threshold, sz.width, sz.height, {0, 1}, 40 * u);
    draw_text(cr, b.x0, b.y0, name, rwy, Align::Left, VAlign::Top);
  }

  const Point centre = L.to_px(0, 0);
  for (const StartGroup& g : start_groups(in, L)) {
    const TextStyle style{13 * u, true, role_colour(g.role), 2.8 * u};
    const std::vector<std::string> lines = label_lines(g.ids);
    double w = 0, line_h = 0;
    for (const std::string& s : lines) {
      const TextSize sz = measure_text(cr, s, style);
      w = std::max(w, sz.width);
      line_h = sz.height;
    }
    const double h = line_h * static_cast<double>(lines.size());
    // Entries on the boundary label outwards, into the quiet margin; others anywhere.
    const double dx = g.anchor.x - centre.x, dy = g.anchor.y - centre.y;
    const double d = std::hypot(dx, dy);
    const bool far_out = d > 0.5 * in.airport.tma_radius_m * L.px_per_m;
    const Point towards = far_out ? Point{dx / d, dy / d} : Point{0, 0};
    const Box b = placer.place(g.anchor, w, h, towards, 90 * u);
    const Point near = b.nearest(g.anchor);
    if (std::hypot(near.x - g.anchor.x, near.y - g.anchor.y) > 9 * u) {  // a leader line
      cairo_move_to(cr, g.anchor.x, g.anchor.y);
      cairo_line_to(cr, near.x, near.y);
      set_colour(cr, role_colour(g.role), 0.7);
      cairo_set_line_width(cr, 1.0 * u);
      cairo_stroke(cr);
    }
    for (std::size_t i = 0; i < lines.size(); ++i) {
      draw_text(cr, b.x0, b.y0 + line_h * static_cast<double>(i), lines[i], style, Align::Left, VAlign::Top);
    }
  }
}

} // namespace tma::plot
