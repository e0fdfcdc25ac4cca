#pragma once
/// @file thrust.hpp
/// @brief Thrust limits: Bartel & Young (2008) two-shaft turbofan model as in OpenAP's
/// thrust.py. Maximum thrust is the climb thrust at zero rate of climb; idle thrust is
/// 0.07 of take-off thrust (data README).
#include <cmath>

#include "atmosphere.hpp"
#include "hd.hpp"
#include "performance_params.hpp"

namespace tma {

/// Take-off thrust (N, all engines) at true airspeed and altitude (Bartel & Young eq. for
/// altitude-dependent take-off thrust).
TMA_HD inline real takeoff_thrust_n(const PerformanceParams& p, real tas_mps, real h_m) {
  const real mach = tas_mps / speed_of_sound(0.0f);  // OpenAP evaluates Mach at sea level here
  const real bpr = p.bypass_ratio;
  const real g0 = 0.0606f * bpr + 0.6337f;
  const real dp = isa_pressure(h_m) / kP0;
  const real a = -0.4327f * dp * dp + 1.3855f * dp + 0.0472f;
  const real z = 0.9106f * dp * dp * dp - 1.7736f * dp * dp + 1.8697f * dp;
  const real x = 0.1377f * dp * dp * dp - 0.4374f * dp * dp + 1.3003f * dp;
  const real ratio = a - 0.377f * (1.0f + bpr) / std::sqrt((1.0f + 0.82f * bpr) * g0) * z * mach +
                     (0.23f + 0.19f * std::sqrt(bpr)) * x * mach * mach;
  return ratio * p.engine_max_thrust_n * static_cast<real>(p.engine_count);
}

/// Maximum climb thrust (N, all engines) at zero rate of climb: the three altitude segments
/// of OpenAP's Thrust.climb (below 10,000 ft, to 30,000 ft, above).
TMA_HD inline real max_thrust_n(const PerformanceParams& p, real tas_mps, real h_m) {
  constexpr real kH10kft = 3048.0f;
  constexpr real kH30kft = 9144.0f;
  constexpr real kP10kft = 69681.7f;  // ISA pressure at 10,000 ft, Pa
  const real v = tas_mps > 5.0f ? tas_mps : 5.0f;
  const real mach = v / speed_of_sound(h_m);
  const real vcas = tas_to_cas(v, h_m);
  const real pr = isa_pressure(h_m) / p.p_cruise_pa;
  const real f_cruise = p.engine_cruise_thrust_n * static_cast<real>(p.engine_count);
  const real vratio = vcas / p.vcas_ref_mps;
  const real roc = 0.0f;
  real ratio;
  if (h_m > kH30kft) {
    const real mratio = mach / p.cruise_mach;
    const real d = -0.4204f * mratio + 1.0824f;
    const real b = std::pow(mratio, -0.11f);
    ratio = d * std::log(pr) + b;
  } else {
    const real a = std::pow(vratio, -0.1f);
    const real n = 2.667e-05f * roc + 0.8633f;
    if (h_m > kH10kft) {
      ratio = a * std::pow(pr, -0.355f * vratio + n);
    } else {
      const real p10r = kP10kft / p.p_cruise_pa;
      const real f10_ratio = a * std::pow(p10r, -0.355f * vratio + n);
      const real m = -1.2043e-1f * vratio - 8.8889e-9f * roc * roc + 2.4444e-5f * roc + 4.7379e-1f;
      ratio = m * pr + (f10_ratio - m * p10r);
    }
  }
  return ratio * f_cruise;
}

/// Idle thrust (N): 0.07 of take-off thrust at the same speed and altitude (data README).
TMA_HD inline real idle_thrust_n(const PerformanceParams& p, real tas_mps, real h_m) {
  return 0.07f * takeoff_thrust_n(p, tas_mps, h_m);
}

/// Thrust limits at one state.
struct ThrustLimits {
  real idle_n;
  real max_n;
};

TMA_HD inline ThrustLimits thrust_limits(const PerformanceParams& p, real tas_mps, real h_m) {
  const real idle = idle_thrust_n(p, tas_mps, h_m);
  real mx = max_thrust_n(p, tas_mps, h_m);
  mx = mx > idle ? mx : idle;
  return {idle, mx};
}

/// Thrust from throttle (SPEC C6).
TMA_HD inline real thrust_from_throttle(const ThrustLimits& lim, real throttle) {
  return lim.idle_n + throttle * (lim.max_n - lim.idle_n);
}

} // namespace tma
