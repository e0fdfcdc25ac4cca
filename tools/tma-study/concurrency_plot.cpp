#include "concurrency_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "axis_ticks.hpp"
#include "canvas.hpp"
#include "chart_frame.hpp"
#include "plot_text.hpp"

namespace tma::study {
namespace {

using plot::Align;
using plot::VAlign;
namespace colour = plot::colour;

constexpr plot::Rgb kSeries = plot::hex(0x1565C0);
constexpr plot::Rgb kQuiet = plot::hex(0x2E7D32);
constexpr plot::Rgb kBusy = plot::hex(0xD84315);

plot::Rgb window_colour(refly::WindowKind k) { return k == refly::WindowKind::Quiet ? kQuiet : kBusy; }

void draw_windows(cairo_t* cr, const ChartFrame& f, const std::vector<refly::StudyWindow>& windows) {
  std::vector<plot::Box> labels;  // placed so far: a label takes the first row where it overlaps none
  for (const refly::StudyWindow& w : windows) {
    const double x0 = f.x_px(w.from_s / 3600.0), x1 = f.x_px(w.to_s / 3600.0);
    cairo_rectangle(cr, x0, f.px.y0, x1 - x0, f.px.height());
    plot::set_colour(cr, window_colour(w.kind), 0.16);
    cairo_fill_preserve(cr);
    plot::set_colour(cr, window_colour(w.kind), 0.8);
    cairo_set_line_width(cr, 1.2);
    cairo_stroke(cr);
    const plot::TextStyle style{15, true, window_colour(w.kind), 3};
    const double half = plot::measure_text(cr, w.label(), style).width / 2 + 4, cx = (x0 + x1) / 2;
    for (int row = 0;; ++row) {
      const plot::Box box{cx - half, f.px.y0 + 8 + 22.0 * row, cx + half, f.px.y0 + 28 + 22.0 * row};
      if (std::none_of(labels.begin(), labels.end(), [&](const plot::Box& b) { return b.overlaps(box); })) {
        labels.push_back(box);
        plot::draw_text(cr, cx, box.y0, w.label(), style, Align::Centre, VAlign::Top);
        break;
      }
    }
  }
}

void draw_series(cairo_t* cr, const ChartFrame& f, const refly::ConcurrencySeries& s) {
  cairo_new_path(cr);
  for (std::size_t k = 0; k < s.active.size(); ++k) {
    const double a = s.bin_start_s(static_cast<int>(k)) / 3600.0, b = s.bin_start_s(static_cast<int>(k) + 1) / 3600.0;
    const double y = f.y_px(s.active[k]);
    if (k == 0) cairo_move_to(cr, f.x_px(a), y);
    cairo_line_to(cr, f.x_px(a), y);
    cairo_line_to(cr, f.x_px(b), y);
  }
  plot::set_colour(cr, kSeries);
  cairo_set_line_width(cr, 1.6);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_stroke(cr);
}

void draw_x_axis(cairo_t* cr, const ChartFrame& f) {
  const double span_h = f.x_hi - f.x_lo;
  const double step_h = span_h > 12 ? 2.0 : plot::nice_step(span_h, 8);
  const plot::TextStyle tick{15, false, colour::kInk, 0};
  plot::set_colour(cr, colour::kInk);
  cairo_set_line_width(cr, 1.2);
  for (const double h : plot::ticks_between(std::ceil(f.x_lo / step_h) * step_h, f.x_hi, step_h)) {
    const double x = f.x_px(h);
    cairo_move_to(cr, x, f.px.y1);
    cairo_line_to(cr, x, f.px.y1 + 6);
    cairo_stroke(cr);
    const double clock_h = std::fmod(h, 24.0);  // h is hours since 1970, whose days start at 00:00 UTC
    const int hh = static_cast<int>(std::floor(clock_h + 1e-9)), mm = static_cast<int>(std::lround((clock_h - hh) * 60)) % 60;
    char text[8];
    std::snprintf(text, sizeof text, "%02d:%02d", hh, mm);
    plot::draw_text(cr, x, f.px.y1 + 9, text, tick, Align::Centre, VAlign::Top);
  }
  plot::draw_text(cr, (f.px.x0 + f.px.x1) / 2, f.px.y1 + 36, "time (UTC)", {16, false, colour::kInk, 0}, Align::Centre,
                  VAlign::Top);
}

void draw_bound(cairo_t* cr, const ChartFrame& f, int quiet_below) {
  const double y = f.y_px(quiet_below);
  cairo_move_to(cr, f.px.x0, y);
  cairo_line_to(cr, f.px.x1, y);
  plot::set_colour(cr, kQuiet);
  cairo_set_line_width(cr, 1.5);
  plot::stroke_dashed(cr, 8, 5);
}

void draw_legend(cairo_t* cr, double x, double y, int quiet_below) {
  const plot::TextStyle text{15, false, colour::kInk, 0};
  cairo_move_to(cr, x, y);
  cairo_line_to(cr, x + 30, y);
  plot::set_colour(cr, kSeries);
  cairo_set_line_width(cr, 2.2);
  cairo_stroke(cr);
  double cx = x + 38;
  plot::draw_text(cr, cx, y, "aircraft active in the TMA (per minute)", text, Align::Left, VAlign::Middle);
  cx += plot::measure_text(cr, "aircraft active in the TMA (per minute)", text).width + 26;
  for (const refly::WindowKind k : {refly::WindowKind::Quiet, refly::WindowKind::Busy}) {
    cairo_rectangle(cr, cx, y - 8, 26, 16);
    plot::set_colour(cr, window_colour(k), 0.25);
    cairo_fill_preserve(cr);
    plot::set_colour(cr, window_colour(k), 0.8);
    cairo_set_line_width(cr, 1.2);
    cairo_stroke(cr);
    const std::string t = k == refly::WindowKind::Quiet ? "low-density window (re-flown)" : "busy window (re-flown)";
    plot::draw_text(cr, cx + 34, y, t, text, Align::Left, VAlign::Middle);
    cx += 34 + plot::measure_text(cr, t, text).width + 26;
  }
  cairo_move_to(cr, cx, y);
  cairo_line_to(cr, cx + 30, y);
  plot::set_colour(cr, kQuiet);
  cairo_set_line_width(cr, 1.5);
  plot::stroke_dashed(cr, 8, 5);
  plot::draw_text(cr, cx + 38, y, "low-density bound (fewer than " + std::to_string(quiet_below) + " aircraft)", text,
                  Align::Left, VAlign::Middle);
}

} // namespace

void render_concurrency(const refly::ConcurrencySeries& s, const std::vector<refly::StudyWindow>& windows,
                        int quiet_below, const std::string& title, const std::string& base, int width_px,
                        int height_px) {
  ChartFrame f;
  f.px = {100, 120, static_cast<double>(width_px) - 30, static_cast<double>(height_px) - 80};
  f.x_lo = s.from_s / 3600.0;
  f.x_hi = s.bin_start_s(static_cast<int>(s.active.size())) / 3600.0;
  if (f.x_hi <= f.x_lo) f.x_hi = f.x_lo + 1;
  const int peak = s.active.empty() ? 0 : *std::max_element(s.active.begin(), s.active.end());
  f.y_lo = 0;
  f.y_hi = std::max(peak, quiet_below) * 1.18 + 1;
  std::string sub = "peak " + std::to_string(peak) + " aircraft; " + std::to_string(windows.size()) +
                    " windows chosen from this series (shaded), each re-flown in closed loop";
  plot::write_png_and_svg(base, width_px, height_px, [&](cairo_t* cr) {
    plot::set_colour(cr, colour::kPage);
    cairo_paint(cr);
    draw_chart_title(cr, f, title, sub);
    draw_y_axis(cr, f, 6, "aircraft active in the TMA");
    cairo_save(cr);
    cairo_rectangle(cr, f.px.x0, f.px.y0, f.px.width(), f.px.height());
    cairo_clip(cr);
    draw_windows(cr, f, windows);
    draw_bound(cr, f, quiet_below);
    draw_series(cr, f, s);
    cairo_restore(cr);
    draw_x_axis(cr, f);
    draw_legend(cr, f.px.x0, 96, quiet_below);
  });
}

} // namespace tma::study
