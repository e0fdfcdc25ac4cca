#pragma once
/// @file fuel_flow.hpp
/// @brief Fuel flow for a required thrust: OpenAP's acropole-derived model (data README).
/// This replaces the report's constant eta in m(k+1) = m(k) - dt eta T(k) (report eq. hor).
#include <cmath>

#include "hd.hpp"
#include "performance_params.hpp"

namespace tma {

/// Thrust ratio r = T / (n Fmax) softly limited to about [0.03, 1.2]: a smooth clamp keeps
/// the fuel model differentiable and never lets a tiny or negative thrust burn nothing.
TMA_HD inline real soft_clamp_thrust_ratio(real r) {
  constexpr real kLo = 0.03f;
  constexpr real kHi = 1.2f;
  constexpr real kWidth = 0.01f;  // softness of the corners
  // Softplus corners: lo + w ln(1 + e^((r - lo) / w)), then the mirror image at the top.
  // Far from a corner (30 widths) the softplus equals the identity to float precision.
  if ((r - kLo) / kWidth < 30.0f) r = kLo + kWidth * std::log1p(std::exp((r - kLo) / kWidth));
  if ((kHi - r) / kWidth < 30.0f) r = kHi - kWidth * std::log1p(std::exp((kHi - r) / kWidth));
  return r;
}

/// Total fuel flow (kg/s, all engines) when the engines deliver thrust_n in total.
TMA_HD inline real fuel_flow_kgps(const PerformanceParams& p, real thrust_n) {
  const real n = static_cast<real>(p.engine_count);
  const real r = soft_clamp_thrust_ratio(thrust_n / (n * p.engine_max_thrust_n));
  const real c1 = p.fuel_c1, c2 = p.fuel_c2, c3 = p.fuel_c3;
  const real per_engine = c1 - std::exp(-c2 * (r * std::exp(c3 * r) - std::log(c1) / c2));
  return n * p.fuel_scale * per_engine;
}

} // namespace tma
