#include "sample_points.hpp"

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace tma::wind_tool {

namespace {

/// Largest step count: ~ 11.5 days at dt = 10 s, far beyond any horizon or day of replay.
constexpr double kMaxSteps = 100000;

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, sep)) out.push_back(field);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

/// A whole field as a finite number, or false.
bool to_number(const std::string& text, double& out) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(t.c_str(), &end);
  return errno == 0 && end == t.c_str() + t.size() && std::isfinite(out);
}

}  // namespace

int step_of_time(double t_s, double dt_s, const std::string& where) {
  const double steps = t_s / dt_s;
  const double whole = std::round(steps);
  if (!(t_s >= 0.0) || std::fabs(steps - whole) > 1e-6 || whole > kMaxSteps) {
    std::ostringstream m;
    m << where << ": t_s = " << t_s << " is not a whole number of steps dt = " << dt_s
      << " s in [0, " << kMaxSteps << "] steps (the field moves on once per step)";
    throw std::invalid_argument(m.str());
  }
  return static_cast<int>(whole);
}

WindPosition parse_point(const std::string& text) {
  const std::vector<std::string> f = split(text, ',');
  std::array<double, 3> v{};
  if (f.size() != 3 || !to_number(f[0], v[0]) || !to_number(f[1], v[1]) || !to_number(f[2], v[2])) {
    throw std::invalid_argument("point '" + text + "' is not x_m,y_m,z_m (three numbers)");
  }
  return WindPosition{static_cast<real>(v[0]), static_cast<real>(v[1]), static_cast<real>(v[2])};
}

std::vector<WindSample> cross_samples(const std::vector<WindPosition>& points, const std::vector<double>& times_s,
                                      double dt_s) {
  std::vector<WindSample> out;
  for (double t : times_s) {
    const int step = step_of_time(t, dt_s, "--times");
    for (const WindPosition& p : points) out.push_back(WindSample{p, t, step});
  }
  return out;
}

std::vector<WindSample> read_sample_csv(const std::string& path, double dt_s) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the file");
  const std::array<std::string, 4> names{"x_m", "y_m", "z_m", "t_s"};
  std::array<int, 4> column{-1, -1, -1, -1};
  std::size_t width = 0;
  std::vector<WindSample> out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string where = path + ":" + std::to_string(number);
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> f = split(t, ',');
    if (width == 0) {  // the header
      for (std::size_t c = 0; c < f.size(); ++c) {
        std::size_t k = 0;
        while (k < names.size() && names[k] != trim(f[c])) ++k;
        if (k == names.size() || column[k] >= 0) {
          throw std::runtime_error(where + ": header column '" + trim(f[c]) +
                                   "' is not one of x_m, y_m, z_m, t_s (each once)");
        }
        column[k] = static_cast<int>(c);
      }
      for (std::size_t k = 0; k < names.size(); ++k) {
        if (column[k] < 0) throw std::runtime_error(where + ": header lacks the column " + names[k]);
      }
      width = f.size();
      continue;
    }
    if (f.size() != width) {
      throw std::runtime_error(where + ": " + std::to_string(f.size()) + " fields, the header has " +
                               std::to_string(width));
    }
    std::array<double, 4> v{};
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (!to_number(f[static_cast<std::size_t>(column[k])], v[k])) {
        throw std::runtime_error(where + ": " + names[k] + " '" + trim(f[static_cast<std::size_t>(column[k])]) +
                                 "' is not a number");
      }
    }
    try {
      out.push_back(WindSample{WindPosition{static_cast<real>(v[0]), static_cast<real>(v[1]), static_cast<real>(v[2])},
                               v[3], step_of_time(v[3], dt_s, where)});
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(e.what());
    }
  }
  if (out.empty()) throw std::runtime_error(path + ": no samples (expected a header x_m,y_m,z_m,t_s and rows)");
  return out;
}

} // namespace tma::wind_tool
