#include "pchip.hpp"

#include <cmath>

namespace tma {

std::vector<double> pchip_slopes(const std::vector<double>& t, const std::vector<double>& v) {
  const std::size_t n = t.size();
  std::vector<double> m(n, 0.0);
  if (n < 2) return m;
  std::vector<double> h(n - 1), d(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    h[k] = t[k + 1] - t[k];
    d[k] = (v[k + 1] - v[k]) / h[k];
  }
  if (n == 2) {
    m[0] = m[1] = d[0];
    return m;
  }
  // Interior: weighted harmonic mean of the neighbouring secants, zero at an extremum.
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (d[k - 1] * d[k] <= 0) continue;
    const double w1 = 2 * h[k] + h[k - 1], w2 = h[k] + 2 * h[k - 1];
    m[k] = (w1 + w2) / (w1 / d[k - 1] + w2 / d[k]);
  }
  // Ends: the three-point one-sided formula, kept monotone (as MATLAB's and SciPy's pchip).
  auto end_slope = [](double h0, double h1, double d0, double d1) {
    double s = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
    if (s * d0 <= 0) return 0.0;
    if (d0 * d1 <= 0 && std::fabs(s) > std::fabs(3 * d0)) return 3 * d0;
    return s;
  };
  m[0] = end_slope(h[0], h[1], d[0], d[1]);
  m[n - 1] = end_slope(h[n - 2], h[n - 3], d[n - 2], d[n - 3]);
  return m;
}

double pchip_value(const std::vector<double>& t, const std::vector<double>& v, const std::vector<double>& m,
                   std::size_t k, double time) {
  const double h = t[k + 1] - t[k];
  const double s = (time - t[k]) / h;
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * v[k] + (s3 - 2 * s2 + s) * h * m[k] + (-2 * s3 + 3 * s2) * v[k + 1] +
         (s3 - s2) * h * m[k + 1];
}

} // namespace tma
