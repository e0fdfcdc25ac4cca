#include "local_linear_smoother.hpp"

#include <cmath>

namespace tma {

std::vector<double> smooth_local_linear(const std::vector<double>& time_s, const std::vector<double>& value,
                                        double half_window_s) {
  const std::size_t n = time_s.size();
  if (half_window_s <= 0 || n < 3) return value;
  std::vector<double> out(n);
  std::size_t lo = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (time_s[i] - time_s[lo] > half_window_s) ++lo;
    // Weighted least squares of v = a + b (t - t_i): the weighted sums of 1, u, u^2, v, u v.
    double s0 = 0, s1 = 0, s2 = 0, sv = 0, suv = 0;
    for (std::size_t j = lo; j < n && time_s[j] - time_s[i] <= half_window_s; ++j) {
      const double u = time_s[j] - time_s[i];
      const double w = 1.0 - std::fabs(u) / (half_window_s * (1.0 + 1e-9));
      s0 += w;
      s1 += w * u;
      s2 += w * u * u;
      sv += w * value[j];
      suv += w * u * value[j];
    }
    const double det = s0 * s2 - s1 * s1;
    // One sample in the window (an isolated point) leaves no slope: keep it.
    out[i] = det > 1e-12 * s0 * s2 ? (s2 * sv - s1 * suv) / det : value[i];
  }
  return out;
}

} // namespace tma
