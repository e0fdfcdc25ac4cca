#include "label_placer.hpp"

#include <cmath>
#include <limits>

namespace tma::plot {

void LabelPlacer::avoid_points(const std::vector<Point>& points) {
  points_.insert(points_.end(), points.begin(), points.end());
}

int LabelPlacer::covered_points(const Box& b) const {
  int n = 0;
  for (const Point& p : points_) n += b.contains(p) ? 1 : 0;
  return n;
}

Box LabelPlacer::place(Point anchor, double w, double h, Point towards, double max_offset) {
  constexpr int kDirections = 16;
  constexpr double kTwoPi = 6.283185307179586;
  const double gap = 0.25 * h;  // between the anchor and the label's nearest edge
  Box best{};
  double best_cost = std::numeric_limits<double>::infinity();
  for (double r = gap; r <= max_offset + 1e-9; r += (r < 4 * h ? 0.5 * h : h)) {
    for (int k = 0; k < kDirections; ++k) {
      const double a = kTwoPi * k / kDirections;
      const double dx = std::cos(a), dy = std::sin(a);
      // The box centre far enough along the direction that its edge is r from the anchor.
      const double reach = std::fabs(dx) * w / 2 + std::fabs(dy) * h / 2;
      const Point c{anchor.x + dx * (r + reach), anchor.y + dy * (r + reach)};
      const Box b{c.x - w / 2, c.y - h / 2, c.x + w / 2, c.y + h / 2};
      if (!b.inside(area_)) continue;
      double cost = 0;
      for (const Box& t : taken_) {
        if (b.overlaps(t)) cost += 1e6;
      }
      cost += 4.0 * covered_points(b.grown(1));
      cost += 0.08 * r;                                        // near its anchor
      cost += 6.0 * (1.0 - (dx * towards.x + dy * towards.y));  // on the preferred side
      if (cost < best_cost) {
        best_cost = cost;
        best = b;
      }
    }
  }
  if (!std::isfinite(best_cost)) {  // nothing fits inside the area: at the anchor, clamped
    best = {anchor.x, anchor.y - h, anchor.x + w, anchor.y};
  }
  taken_.push_back(best.grown(2));
  return best;
}

Box LabelPlacer::place_best(const std::vector<Box>& candidates) {
  Box best = candidates.front();
  int best_points = std::numeric_limits<int>::max();
  for (const Box& b : candidates) {
    if (!b.inside(area_)) continue;
    bool clear = true;
    for (const Box& t : taken_) clear = clear && !b.overlaps(t);
    if (!clear) continue;
    const int n = covered_points(b.grown(1));
    if (n < best_points) {
      best_points = n;
      best = b;
    }
  }
  taken_.push_back(best.grown(2));
  return best;
}

} // namespace tma::plot
