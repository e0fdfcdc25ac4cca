#include "markers.hpp"

namespace tma::plot {

Marker end_marker(Outcome outcome) {
  switch (outcome) {
    case Outcome::Landed: return Marker::Landed;
    case Outcome::Exited: return Marker::Exited;
    case Outcome::Failed: return Marker::Failed;
    case Outcome::NotEntered:
    case Outcome::Flying: return Marker::Flying;
  }
  return Marker::Flying;
}

const char* marker_label(Marker marker) {
  switch (marker) {
    case Marker::Start: return "start";
    case Marker::Minute: return "position every minute";
    case Marker::Landed: return "landed (entered the landing envelope)";
    case Marker::Exited: return "exited the TMA";
    case Marker::Flying: return "still flying at the run's end";
    case Marker::Failed: return "failed";
  }
  return "";
}

void draw_marker(cairo_t* cr, Marker marker, double x, double y, double r, Rgb c) {
  cairo_save(cr);
  cairo_new_path(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  const double rim = 0.35 * r;
  switch (marker) {
    case Marker::Start:
      cairo_arc(cr, x, y, r, 0, 6.283185307179586);
      set_colour(cr, colour::kPage);
      cairo_fill_preserve(cr);
      set_colour(cr, c);
      cairo_set_line_width(cr, rim);
      cairo_stroke(cr);
      break;
    case Marker::Minute:
      cairo_arc(cr, x, y, r, 0, 6.283185307179586);
      set_colour(cr, colour::kPage);
      cairo_fill(cr);
      cairo_arc(cr, x, y, 0.62 * r, 0, 6.283185307179586);
      set_colour(cr, c);
      cairo_fill(cr);
      break;
    case Marker::Landed:
      cairo_move_to(cr, x, y - 1.3 * r);
      cairo_line_to(cr, x + 1.3 * r, y);
      cairo_line_to(cr, x, y + 1.3 * r);
      cairo_line_to(cr, x - 1.3 * r, y);
      cairo_close_path(cr);
      set_colour(cr, c);
      cairo_fill_preserve(cr);
      set_colour(cr, colour::kPage);
      cairo_set_line_width(cr, 0.5 * rim);
      cairo_stroke(cr);
      break;
    case Marker::Exited:
    case Marker::Flying:
      cairo_rectangle(cr, x - r, y - r, 2 * r, 2 * r);
      set_colour(cr, marker == Marker::Exited ? c : colour::kPage);
      cairo_fill_preserve(cr);
      set_colour(cr, marker == Marker::Exited ? colour::kPage : c);
      cairo_set_line_width(cr, marker == Marker::Exited ? 0.5 * rim : rim);
      cairo_stroke(cr);
      break;
    case Marker::Failed:
      cairo_move_to(cr, x - r, y - r);
      cairo_line_to(cr, x + r, y + r);
      cairo_move_to(cr, x + r, y - r);
      cairo_line_to(cr, x - r, y + r);
      set_colour(cr, colour::kFailure);
      cairo_set_line_width(cr, 1.4 * rim);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
      cairo_stroke(cr);
      break;
  }
  cairo_restore(cr);
}

} // namespace tma::plot
