#pragma once
/// @file performance.hpp
/// @brief Host-side set-up of performance data: derived coefficients and the built-in A320.
#include <string>

#include "performance_params.hpp"

namespace tma {

/// Fills the derived fields of `p` (approach drag polar with OpenAP's non-clean formulas at
/// kApproachFlapDeg, thrust-model references). Call once after the raw fields are set.
void finalise_performance(PerformanceParams& p);

/// The built-in default type: Airbus A320 with CFM56-5B4 (data README "A320" numbers).
PerformanceParams a320_performance();

/// Checks that a filled record is physically sensible; returns an empty string when it is,
/// otherwise what is wrong (for a clear load-time error).
std::string validate_performance(const PerformanceParams& p);

} // namespace tma
