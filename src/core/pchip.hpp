#pragma once
/// @file pchip.hpp
/// @brief Monotone piecewise cubic Hermite interpolation (Fritsch & Carlson 1980): a curve
/// through the samples with a continuous slope that never overshoots between them, so an
/// interpolated height or speed between two recorded samples stays between their values
/// (a level-off does not become a bump that burns fuel).
#include <cstddef>
#include <vector>

namespace tma {

/// The slope at each sample (same length; zero for a single sample). Times must increase.
std::vector<double> pchip_slopes(const std::vector<double>& time_s, const std::vector<double>& value);

/// The curve on interval [k, k+1] at time t.
double pchip_value(const std::vector<double>& time_s, const std::vector<double>& value,
                   const std::vector<double>& slope, std::size_t k, double t);

} // namespace tma
