#pragma once
/// @file fuel_estimate_1.hpp
/// @brief The report's fuel estimate 1 (section "Fuel Estimate 1"): between two samples the
/// aircraft flies the heading recorded at the first, changing its airspeed to the second's;
/// whatever separates the model's position from the recorded one is taken as wind. The model
/// run backwards gives the controls, the thrust and from it the burn.
#include <vector>

#include "fuel_estimate.hpp"
#include "performance_params.hpp"
#include "recorded_sample.hpp"

namespace tma {

/// Estimate 1 over a recorded flight starting at mass m(1) = start_mass_kg. Per step k -> k+1:
///   gamma = asin((z1 - z0) / (dt v0)),  phi from chi0 -> chi1 (SPEC C3),
///   w = (p1 - p0) / dt - v0 (cos chi0, sin chi0) cos gamma,
///   T = m (v1 - v0) / dt + D + m g sin gamma,  m -= dt FF(T)   (report eq. FE1, with the
/// model's fuel flow in place of eta T). A step the model flies within its thrust limits
/// reproduces z1, v1, chi1 and the position exactly (FuelEstimateStep::predicted).
FuelEstimate fuel_estimate_1(const PerformanceParams& p, const std::vector<RecordedSample>& track,
                             real start_mass_kg, const FuelEstimateSettings& settings = {});

} // namespace tma
