#include "track_geometry.hpp"

#include <cmath>

namespace tma::plot {

std::vector<MinuteMark> minute_marks(const Track& t) {
  std::vector<MinuteMark> marks;
  std::size_t i = 1;
  for (double m = std::ceil(t.rows.front().time_s / 60.0) * 60.0; m <= t.rows.back().time_s; m += 60.0) {
    while (i < t.rows.size() && t.rows[i].time_s < m) ++i;
    if (i >= t.rows.size()) i = t.rows.size() - 1;
    const TrajectoryRow& b = t.rows[i];
    const TrajectoryRow& a = i > 0 ? t.rows[i - 1] : b;
    const double span = b.time_s - a.time_s;
    const double f = span > 0 ? (m - a.time_s) / span : 1.0;
    marks.push_back({m, a.state.x_m + f * (b.state.x_m - a.state.x_m), a.state.y_m + f * (b.state.y_m - a.state.y_m)});
  }
  return marks;
}

std::vector<Point> densify(const std::vector<Point>& line, double spacing) {
  std::vector<Point> out;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (i > 0) {
      const Point a = line[i - 1], b = line[i];
      const int n = static_cast<int>(std::hypot(b.x - a.x, b.y - a.y) / spacing);
      for (int k = 1; k <= n; ++k) {
        const double f = static_cast<double>(k) / (n + 1);
        out.push_back({a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)});
      }
    }
    out.push_back(line[i]);
  }
  return out;
}

} // namespace tma::plot
