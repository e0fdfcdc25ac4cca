#pragma once
/// @file real_conversion.hpp
/// @brief IDL doubles to the model's float: exact for values that were floats, and +-inf
/// beyond the float range (then rejected as not finite) rather than an undefined conversion.
#include <limits>

#include "core/constants.hpp"

namespace tma::dds {

inline real to_real(double v) {
  constexpr double kMax = std::numeric_limits<real>::max();
  if (v > kMax) return std::numeric_limits<real>::infinity();
  if (v < -kMax) return -std::numeric_limits<real>::infinity();
  return static_cast<real>(v);
}

} // namespace tma::dds
