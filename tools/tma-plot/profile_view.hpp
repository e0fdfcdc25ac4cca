#pragma once
/// @file profile_view.hpp
/// @brief Picture 2: height (ft above the field) and true airspeed (kt) against run time for
/// every aircraft, coloured by role, one panel each (stacked, sharing the time axis), with
/// the model's limits as reference lines.
#include <cairo.h>

#include <string>

#include "plot_geometry.hpp"
#include "plot_input.hpp"

namespace tma::plot {

/// One panel: its box and the value range it shows.
struct ProfilePanel {
  Box px{};
  double lo = 0, hi = 1, step = 1;  ///< value range and tick step (ft or kt)
  double y(double v) const { return px.y1 - (v - lo) / (hi - lo) * px.height(); }
};

struct ProfileLayout {
  double ui = 1;
  double t_max_min = 1, t_step_min = 1;  ///< the shared time axis, minutes
  ProfilePanel height;                   ///< feet above the field
  ProfilePanel speed;                    ///< knots TAS
  double x(double t_s) const { return height.px.x0 + t_s / 60.0 / t_max_min * height.px.width(); }
  Point height_point(double t_s, double z_m) const;
  Point speed_point(double t_s, double tas_mps) const;
};

/// Throws std::invalid_argument when the size leaves no room for the panels.
ProfileLayout profile_layout(const PlotInput& in, int width_px, int height_px);

void draw_profile(cairo_t* cr, const PlotInput& in, const ProfileLayout& layout);

/// Writes `<base>.png` and `<base>.svg`.
void render_profile(const PlotInput& in, const std::string& base, int width_px, int height_px);

} // namespace tma::plot
