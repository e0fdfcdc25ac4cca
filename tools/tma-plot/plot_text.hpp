#pragma once
/// @file plot_text.hpp
/// @brief Numbers as the pictures print them.
#include <string>

namespace tma::plot {

/// `v` with `decimals` decimals.
std::string fixed(double v, int decimals);
/// `v` rounded to a whole number with thousands separated by commas (3,959).
std::string grouped(double v);
/// A tick value with as many decimals as its step needs (10, 2.5, 0.25).
std::string tick_label(double v, double step);

} // namespace tma::plot
