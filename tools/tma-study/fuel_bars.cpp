#include "fuel_bars.hpp"

#include <algorithm>
#include <cmath>

#include "canvas.hpp"
#include "chart_frame.hpp"
#include "plot_text.hpp"

namespace tma::study {
namespace {

using plot::Align;
using plot::VAlign;
namespace colour = plot::colour;

constexpr plot::Rgb kSimulated = plot::hex(0x1565C0);
constexpr plot::Rgb kRecorded = plot::hex(0x9AA5B1);
constexpr double kSlotPx = 46;  ///< one flight's two bars and the gap after them
constexpr std::size_t kPanelSlots = 36;  ///< flights on one panel at most

/// The mark above a flight's bars when its outcome is not a plain finish in the window.
std::string flag_of(const refly::ReflyRow& r) {
  if (!r.simulated) return "not flown";
  std::string f;
  if (!r.finished_in_window) f = r.outcome.rfind("landed", 0) == 0 || r.outcome.rfind("exited", 0) == 0 ? "late" : "!";
  if (r.separation_loss_steps > 0) f += f.empty() ? "sep" : " sep";
  return f;
}

void draw_bar(cairo_t* cr, const ChartFrame& f, double x, double w, double kg, plot::Rgb c) {
  const double top = f.y_px(kg), base = f.y_px(0);
  cairo_rectangle(cr, x, top, w, base - top);
  plot::set_colour(cr, c);
  cairo_fill(cr);
}

void draw_legend(cairo_t* cr, double x, double y) {
  const plot::TextStyle text{15, false, colour::kInk, 0};
  const auto swatch = [&](plot::Rgb c, const std::string& label) {
    cairo_rectangle(cr, x, y - 8, 22, 16);
    plot::set_colour(cr, c);
    cairo_fill(cr);
    plot::draw_text(cr, x + 30, y, label, text, Align::Left, VAlign::Middle);
    x += 30 + plot::measure_text(cr, label, text).width + 28;
  };
  swatch(kSimulated, "simulated F_s");
  swatch(kRecorded, "recorded mean of F_1 and F_2 (whisker: F_1 to F_2)");
  plot::draw_text(cr, x, y, "marks: late = finished after the window, ! = not finished or failed, sep = lost separation",
                  {14, false, colour::kMutedInk, 0}, Align::Left, VAlign::Middle);
}

/// One panel: the rows [first, first + slots) on a frame, their bars, marks and labels.
void draw_panel(cairo_t* cr, const ChartFrame& f, const std::vector<refly::ReflyRow>& rows, std::size_t first) {
  draw_y_axis(cr, f, 6, "fuel in the TMA (kg)");
  const plot::TextStyle id_style{13, false, colour::kInk, 0};
  const plot::TextStyle flag_style{13, true, colour::kFailure, 2};
  const double slot = f.x_px(1) - f.x_px(0), bar_w = 0.36 * slot, gap = 0.14 * slot;
  for (std::size_t i = first; i < rows.size() && static_cast<double>(i - first) < f.x_hi; ++i) {
    const refly::ReflyRow& r = rows[i];
    const double x0 = f.x_px(static_cast<double>(i - first));
    if (r.simulated) {
      draw_bar(cr, f, x0 + gap, bar_w, r.fs_kg, kSimulated);
      draw_bar(cr, f, x0 + gap + bar_w, bar_w, r.mean_kg, kRecorded);
      const double wx = x0 + gap + 1.5 * bar_w;
      cairo_move_to(cr, wx, f.y_px(r.f1_kg));
      cairo_line_to(cr, wx, f.y_px(r.f2_kg));
      plot::set_colour(cr, colour::kInk);
      cairo_set_line_width(cr, 1.4);
      cairo_stroke(cr);
    }
    const std::string flag = flag_of(r);
    if (!flag.empty()) {
      const double y = r.simulated ? f.y_px(std::max(r.fs_kg, std::max(r.f1_kg, r.f2_kg))) - 4 : f.y_px(0) - 4;
      plot::draw_vertical_text(cr, x0 + gap + bar_w, y - 0.5 * plot::measure_text(cr, flag, flag_style).width, flag,
                               flag_style);
    }
    // The flight's id and type, written down from under its bars.
    const std::string label = r.id + " " + r.type + (r.role == "arrival" ? " arr" : r.role == "departure" ? " dep" : "");
    const double w = plot::measure_text(cr, label, id_style).width;
    plot::draw_vertical_text(cr, x0 + gap + bar_w, f.px.y1 + 8 + w / 2, label, id_style);
  }
}

} // namespace

void render_fuel_bars(const std::vector<refly::ReflyRow>& rows, const std::string& title, const std::string& subtitle,
                      const std::string& base) {
  // A busy hour has 60-70 flights: more than kPanelSlots go on panels stacked one above the
  // other, on one fuel scale, so the picture stays readable at its width.
  const std::size_t n = std::max<std::size_t>(rows.size(), 1);
  const std::size_t panels = (n + kPanelSlots - 1) / kPanelSlots;
  const std::size_t slots = (n + panels - 1) / panels;
  const int width_px = static_cast<int>(std::max(1400.0, 150 + static_cast<double>(slots) * kSlotPx));
  const double header_px = 130, panel_px = 600, labels_px = 170;
  const int height_px = static_cast<int>(header_px + panel_px * static_cast<double>(panels));
  double top = 1;
  for (const refly::ReflyRow& r : rows) {
    if (r.simulated) top = std::max({top, r.fs_kg, r.f1_kg, r.f2_kg, r.mean_kg});
  }
  const auto frame = [&](std::size_t p) {
    ChartFrame f;
    const double y0 = header_px + panel_px * static_cast<double>(p) + (p == 0 ? 0 : 20);
    f.px = {110, y0, static_cast<double>(width_px) - 40, header_px + panel_px * static_cast<double>(p + 1) - labels_px};
    f.x_lo = 0;
    f.x_hi = static_cast<double>(slots);
    f.y_lo = 0;
    f.y_hi = top * 1.22;  // room for the marks above the tallest bar
    return f;
  };
  plot::write_png_and_svg(base, width_px, height_px, [&](cairo_t* cr) {
    plot::set_colour(cr, colour::kPage);
    cairo_paint(cr);
    draw_chart_title(cr, frame(0), title, subtitle);
    draw_legend(cr, frame(0).px.x0, 100);
    for (std::size_t p = 0; p < panels; ++p) draw_panel(cr, frame(p), rows, p * slots);
  });
}

} // namespace tma::study
