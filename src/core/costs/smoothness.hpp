#pragma once
/// @file smoothness.hpp
/// @brief Per-step smoothness term (issue 15, "plans a pilot could fly"): the change of
/// throttle, bank and climb angle from the previous step's control, each against its scale
/// (SmoothnessScales), 1 for no change and 0 at the scale or beyond. The first step is
/// scored against the control flown now (AircraftTask::previous_control), so a plan that
/// starts by reversing the climb scores less. Without it, the chosen plan's first control,
/// the only one flown, is close to a draw from the initial uniform controls, and height
/// went up and down every step or two.
#include <cmath>

#include "../aircraft_state.hpp"
#include "../hd.hpp"
#include "../model_settings.hpp"

namespace tma {

TMA_HD inline real control_change_score(const SmoothnessScales& s, const Control& from, const Control& to) {
  const real change = (std::fabs(to.throttle - from.throttle) / s.throttle +
                       std::fabs(to.bank_rad - from.bank_rad) / s.bank_rad +
                       std::fabs(to.climb_rad - from.climb_rad) / s.climb_rad) *
                      (1.0f / 3.0f);
  return change >= 1.0f ? 0.0f : 1.0f - change;
}

} // namespace tma
