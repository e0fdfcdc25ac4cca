#pragma once
/// @file axis_ticks.hpp
/// @brief Round tick values for an axis (steps of 1, 2 or 5 times a power of ten).
#include <vector>

namespace tma::plot {

/// A step of 1, 2, 2.5 or 5 x 10^k giving about `target` intervals over `span` (> 0).
double nice_step(double span, int target);

/// The largest 1, 2 or 5 x 10^k not above `value` (> 0): a scale bar's length.
double nice_floor(double value);

/// The multiples of `step` in [lo, hi] (with a little slack for rounding).
std::vector<double> ticks_between(double lo, double hi, double step);

/// `value` rounded up to a multiple of `step`.
double round_up(double value, double step);

} // namespace tma::plot
