#include "plot_text.hpp"

#include <cmath>
#include <cstdio>

namespace tma::plot {

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s == "-0" || s.rfind("-0.", 0) == 0) {  // no "-0" for a value that rounds to zero
    if (std::stod(s) == 0.0) s.erase(0, 1);
  }
  return s;
}

std::string grouped(double v) {
  std::string digits = fixed(std::fabs(v), 0);
  for (int i = static_cast<int>(digits.size()) - 3; i > 0; i -= 3) digits.insert(static_cast<std::size_t>(i), ",");
  return (std::round(v) < 0 ? "-" : "") + digits;
}

std::string tick_label(double v, double step) {
  int decimals = 0;
  for (double s = step; decimals < 6 && std::fabs(s - std::round(s)) > 1e-6; s *= 10) ++decimals;
  return std::fabs(v) >= 1000 && decimals == 0 ? grouped(v) : fixed(v, decimals);
}

} // namespace tma::plot
