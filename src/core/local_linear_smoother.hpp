#pragma once
/// @file local_linear_smoother.hpp
/// @brief Smoothing of an unevenly sampled series by local linear regression: each value is
/// replaced by the value at its own time of a line fitted, with triangular weights, to the
/// samples within a half-window. A line (not a mean) keeps steady climbs and accelerations
/// unbiased, which is what a fuel estimate needs from a noisy recorded height or speed.
#include <vector>

namespace tma {

/// The smoothed series (same length). half_window_s <= 0, or fewer than 3 samples, returns
/// the input unchanged. Times must increase.
std::vector<double> smooth_local_linear(const std::vector<double>& time_s, const std::vector<double>& value,
                                        double half_window_s);

} // namespace tma
