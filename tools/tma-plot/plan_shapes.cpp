#include "plan_shapes.hpp"

#include <cmath>

namespace tma::plot {

Point from_runway_frame(const RunwayFrame& f, double xr, double yr) {
  return {f.threshold_x_m + xr * f.cos_axis - yr * f.sin_axis, f.threshold_y_m + xr * f.sin_axis + yr * f.cos_axis};
}

std::vector<Point> envelope_outline(const PlotInput& in) {
  const RunwayFrame f = in.airport.runway(in.airport.arrival_runway).frame();
  const LandingEnvelope& e = in.model.landing;
  std::vector<Point> w{from_runway_frame(f, 0, 0)};
  constexpr int kArc = 24;
  for (int k = 0; k <= kArc; ++k) {
    const double a = -e.cone_rad + 2.0 * e.cone_rad * k / kArc;
    w.push_back(from_runway_frame(f, e.radius_m * std::cos(a), e.radius_m * std::sin(a)));
  }
  w.push_back(w.front());
  return w;
}

RunwayEnds runway_ends(const Runway& r, const PlanLayout& L) {
  return {L.to_px(r.threshold_x_m, r.threshold_y_m),
          L.to_px(r.threshold_x_m + r.length_m * std::cos(r.landing_chi_rad),
                  r.threshold_y_m + r.length_m * std::sin(r.landing_chi_rad))};
}

} // namespace tma::plot
