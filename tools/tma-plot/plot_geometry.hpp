#pragma once
/// @file plot_geometry.hpp
/// @brief Points and boxes of a picture (pixels, y down) or of the map (metres, y north).
namespace tma::plot {

struct Point {
  double x, y;
};

/// An axis-aligned box, x0 <= x1 and y0 <= y1.
struct Box {
  double x0, y0, x1, y1;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  bool contains(Point p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  bool inside(const Box& o) const { return x0 >= o.x0 && x1 <= o.x1 && y0 >= o.y0 && y1 <= o.y1; }
  Box grown(double m) const { return {x0 - m, y0 - m, x1 + m, y1 + m}; }
  /// The point of the box nearest to p (p itself when inside).
  Point nearest(Point p) const { return {p.x < x0 ? x0 : (p.x > x1 ? x1 : p.x), p.y < y0 ? y0 : (p.y > y1 ? y1 : p.y)}; }
};

} // namespace tma::plot
