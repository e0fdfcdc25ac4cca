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
TMA_HD inline real takeoff_thrust_n(const PerformanceParams& p, real tas_mps, const Air& air) {
  constexpr real kSoundSeaLevel = 340.294f;  // OpenAP evaluates this Mach at sea level
  const real mach = tas_mps / kSoundSeaLevel;
  const real dp = air.pressure_pa / kP0;
  const real a = -0.4327f * dp * dp + 1.3855f * dp + 0.0472f;
  const real z = 0.9106f * dp * dp * dp - 1.7736f * dp * dp + 1.8697f * dp;
  const real x = 0.1377f * dp * dp * dp - 0.4374f * dp * dp + 1.3003f * dp;
  // p.takeoff_mach_coef = 0.377 (1 + bpr) / sqrt((1 + 0.82 bpr) G0), G0 = 0.0606 bpr + 0.6337;
  // p.takeoff_mach2_coef = 0.23 + 0.19 sqrt(bpr) (filled by finalise_performance).
  const real ratio = a - p.takeoff_mach_coef * z * mach + p.takeoff_mach2_coef * x * mach * mach;
  return ratio * p.engine_max_thrust_n * static_cast<real>(p.engine_count);
}

TMA_HD inline real takeoff_thrust_n(const PerformanceParams& p, real tas_mps, real h_m) {
  return takeoff_thrust_n(p, tas_mps, isa_air(h_m));
}

/// Maximum climb thrust (N, all engines) at zero rate of climb: the three altitude segments
/// of OpenAP's Thrust.climb (below 10,000 ft, to 30,000 ft, above).
TMA_HD inline real max_thrust_n(const PerformanceParams& p, real tas_mps, real h_m, const Air& air) {
  constexpr real kH10kft = 3048.0f;
  constexpr real kH30kft = 9144.0f;
  constexpr real kP10kft = 69681.7f;  // ISA pressure at 10,000 ft, Pa
  const real v = tas_mps > 5.144f ? tas_mps : 5.144f;  // OpenAP floors the speed at 10 kt
  const real mach = v / air.sound_mps;
  const real vcas = tas_to_cas(v, air);
  const real pr = air.pressure_pa / p.p_cruise_pa;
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

TMA_HD inline real max_thrust_n(const PerformanceParams& p, real tas_mps, real h_m) {
  return max_thrust_n(p, tas_mps, h_m, isa_air(h_m));
}

/// Idle thrust (N): 0.07 of take-off thrust at the same speed and altitude (data README).
TMA_HD inline real idle_thrust_n(const PerformanceParams& p, real tas_mps, const Air& air) {
  return 0.07f * takeoff_thrust_n(p, tas_mps, air);
}

TMA_HD inline real idle_thrust_n(const PerformanceParams& p, real tas_mps, real h_m) {
  return idle_thrust_n(p, tas_mps, isa_air(h_m));
}

/// Thrust limits at one state.
struct ThrustLimits {
  real idle_n;
  real max_n;
};

TMA_HD inline ThrustLimits thrust_limits(const PerformanceParams& p, real tas_mps, real h_m, const Air& air) {
  const real idle = idle_thrust_n(p, tas_mps, air);
  real mx = max_thrust_n(p, tas_mps, h_m, air);
  mx = mx > idle ? mx : idle;
  return {idle, mx};
}

TMA_HD inline ThrustLimits thrust_limits(const PerformanceParams& p, real tas_mps, real h_m) {
  return thrust_limits(p, tas_mps, h_m, isa_air(h_m));
}

/// Thrust from throttle (SPEC C6).
TMA_HD inline real thrust_from_throttle(const ThrustLimits& lim, real throttle) {
  return lim.idle_n + throttle * (lim.max_n - lim.idle_n);
}

} // namespace tma
