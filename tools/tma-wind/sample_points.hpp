#pragma once
/// @file sample_points.hpp
/// @brief Where and when tma-wind samples the field: a CSV list (x_m, y_m, z_m, t_s), or
/// points given on the command line crossed with a list of times. The field moves on once
/// per step dt (as in a rollout and in the plant), so every time must be a whole number of
/// steps from 0.
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "core/wind_covariance.hpp"

namespace tma::wind_tool {

struct WindSample {
  WindPosition at;
  double t_s;
  int step;  ///< t_s / dt
};

/// Reads a CSV whose header names the columns x_m, y_m, z_m, t_s (any order, no others);
/// blank lines and lines starting with '#' are skipped. Throws std::runtime_error
/// "<file>:<line>: ..." on a bad line.
std::vector<WindSample> read_sample_csv(const std::string& path, double dt_s);

/// Every point at every time, points fastest.
std::vector<WindSample> cross_samples(const std::vector<WindPosition>& points, const std::vector<double>& times_s,
                                      double dt_s);

/// "x,y,z" in metres; throws std::invalid_argument naming the text.
WindPosition parse_point(const std::string& text);

/// The step of a time: t_s / dt when that is a whole number >= 0; otherwise throws
/// std::invalid_argument with `where` in the message.
int step_of_time(double t_s, double dt_s, const std::string& where);

} // namespace tma::wind_tool
