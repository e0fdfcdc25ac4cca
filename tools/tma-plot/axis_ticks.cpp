#include "axis_ticks.hpp"

#include <cmath>

namespace tma::plot {

double nice_step(double span, int target) {
  const double raw = span / (target > 0 ? target : 1);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 2.5, 5.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10.0 * p;
}

double nice_floor(double value) {
  const double p = std::pow(10.0, std::floor(std::log10(value)));
  for (const double m : {5.0, 2.0, 1.0}) {
    if (m * p <= value * (1 + 1e-9)) return m * p;
  }
  return p;
}

std::vector<double> ticks_between(double lo, double hi, double step) {
  std::vector<double> t;
  const double eps = step * 1e-9;
  for (double k = std::ceil((lo - eps) / step); k * step <= hi + eps; k += 1.0) t.push_back(k * step);
  return t;
}

double round_up(double value, double step) { return std::ceil(value / step - 1e-9) * step; }

} // namespace tma::plot
