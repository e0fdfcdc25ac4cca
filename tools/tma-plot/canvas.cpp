#include "canvas.hpp"

#include <cairo-svg.h>

#include <memory>
#include <stdexcept>

namespace tma::plot {

namespace {

// DejaVu Sans ships with every Debian fontconfig; cairo falls back to its default sans when
// it is absent.
constexpr const char* kFont = "DejaVu Sans";

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using Context = std::unique_ptr<cairo_t, ContextDeleter>;

void use_style(cairo_t* cr, const TextStyle& style) {
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL, style.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, style.size_px);
}

void check(cairo_status_t status, const std::string& file, const char* doing) {
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(file + ": cannot " + doing + ": " + cairo_status_to_string(status));
  }
}

/// Draws on a fresh context of `surface` and checks that cairo had no error.
void draw_on(cairo_surface_t* surface, const std::string& file, const std::function<void(cairo_t*)>& draw) {
  check(cairo_surface_status(surface), file, "create the picture");
  const Context cr(cairo_create(surface));
  draw(cr.get());
  check(cairo_status(cr.get()), file, "draw the picture");
}

}  // namespace

Rgb role_colour(Role role) { return role == Role::Arrival ? colour::kArrival : colour::kDeparture; }

void set_colour(cairo_t* cr, Rgb c, double alpha) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

TextSize measure_text(cairo_t* cr, const std::string& text, const TextStyle& style) {
  cairo_save(cr);
  use_style(cr, style);
  cairo_text_extents_t te;
  cairo_font_extents_t fe;
  cairo_text_extents(cr, text.c_str(), &te);
  cairo_font_extents(cr, &fe);
  cairo_restore(cr);
  return {te.x_advance, fe.ascent + fe.descent, fe.ascent};
}

void draw_text(cairo_t* cr, double x, double y, const std::string& text, const TextStyle& style, Align align,
               VAlign valign) {
  const TextSize sz = measure_text(cr, text, style);
  double left = x;
  if (align == Align::Centre) left -= sz.width / 2;
  if (align == Align::Right) left -= sz.width;
  double baseline = y;
  if (valign == VAlign::Top) baseline = y + sz.ascent;
  if (valign == VAlign::Middle) baseline = y + sz.ascent - sz.height / 2;
  if (valign == VAlign::Bottom) baseline = y + sz.ascent - sz.height;
  cairo_save(cr);
  use_style(cr, style);
  cairo_move_to(cr, left, baseline);
  if (style.halo_px > 0) {
    cairo_text_path(cr, text.c_str());
    set_colour(cr, colour::kPage, 0.9);
    cairo_set_line_width(cr, 2 * style.halo_px);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke_preserve(cr);
    set_colour(cr, style.colour);
    cairo_fill(cr);
  } else {
    set_colour(cr, style.colour);
    cairo_show_text(cr, text.c_str());
  }
  cairo_restore(cr);
}

void draw_vertical_text(cairo_t* cr, double x, double y, const std::string& text, const TextStyle& style) {
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, -1.5707963267948966);
  draw_text(cr, 0, 0, text, style, Align::Centre, VAlign::Middle);
  cairo_restore(cr);
}

void stroke_dashed(cairo_t* cr, double on_px, double off_px) {
  const double dash[2] = {on_px, off_px};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
}

void write_png_and_svg(const std::string& base, int width, int height, const std::function<void(cairo_t*)>& draw) {
  const std::string png = base + ".png";
  const Surface image(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height));
  draw_on(image.get(), png, draw);
  check(cairo_surface_write_to_png(image.get(), png.c_str()), png, "write the file");

  const std::string svg = base + ".svg";
  const Surface vector(cairo_svg_surface_create(svg.c_str(), width, height));
  draw_on(vector.get(), svg, draw);
  cairo_surface_finish(vector.get());
  check(cairo_surface_status(vector.get()), svg, "write the file");
}

} // namespace tma::plot
