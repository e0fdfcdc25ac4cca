#include "streamlines.hpp"

#include <cmath>

#include "core/flow_field.hpp"

namespace tma::plot {

namespace {

double heading_at(const RunwayFrame& f, const FlowFieldSettings& field, Point at) {
  return flow_heading(f, field, static_cast<real>(at.x), static_cast<real>(at.y));
}

}  // namespace

Streamlines flow_streamlines(const RunwayFrame& f, const FlowFieldSettings& field, real tma_radius_m, const StreamlineSettings& s) {
  Streamlines out;
  const double ds = s.step_m;
  const double tma = tma_radius_m;
  const double limit_m = 3.0 * 2.0 * kPi * tma;
  const Point threshold{f.threshold_x_m, f.threshold_y_m};
  for (double b = 0.0; b < 360.0 - 1e-9; b += s.spacing_deg) {
    const double theta = (90.0 - b) * kDegToRad;  // compass bearing to position angle
    Point p{tma * std::cos(theta), tma * std::sin(theta)};
    std::vector<Point> line{p};
    for (double flown = 0; flown < limit_m; flown += ds) {
      if (std::hypot(p.x - threshold.x, p.y - threshold.y) < ds) {
        line.push_back(threshold);
        break;
      }
      const double chi0 = heading_at(f, field, p);
      const Point mid{p.x + 0.5 * ds * std::cos(chi0), p.y + 0.5 * ds * std::sin(chi0)};
      const double chi = heading_at(f, field, mid);
      if (!std::isfinite(chi0) || !std::isfinite(chi)) {
        out.non_finite.push_back(std::isfinite(chi0) ? mid : p);
        break;
      }
      p = {p.x + ds * std::cos(chi), p.y + ds * std::sin(chi)};
      // Pure SPEC E4 leads out of the TMA behind the runway; the bounded field's limit
      // circles may pass just outside it, so only a line well outside stops.
      if (std::hypot(p.x, p.y) > tma * 1.1) break;
      line.push_back(p);
    }
    if (line.size() >= 3) out.lines.push_back(std::move(line));
  }
  return out;
}

} // namespace tma::plot
