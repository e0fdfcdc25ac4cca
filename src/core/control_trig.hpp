#pragma once
/// @file control_trig.hpp
/// @brief The trigonometry of one control. A control is fixed for all the disturbance
/// samples of a particle, so the backends compute this once per (particle, aircraft, step)
/// instead of once per sample: five of the thirty-odd transcendental calls of a rollout step.
#include <cmath>

#include "aircraft_state.hpp"
#include "hd.hpp"

namespace tma {

/// 16-byte aligned: one 16-byte access on the GPU.
struct alignas(16) ControlTrig {
  real cos_climb;
  real sin_climb;
  real cos_bank;
  real tan_bank;
};

TMA_HD inline ControlTrig control_trig(real climb_rad, real bank_rad) {
  return ControlTrig{std::cos(climb_rad), std::sin(climb_rad), std::cos(bank_rad), std::tan(bank_rad)};
}

TMA_HD inline ControlTrig control_trig(const Control& c) { return control_trig(c.climb_rad, c.bank_rad); }

} // namespace tma
