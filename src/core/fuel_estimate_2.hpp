#pragma once
/// @file fuel_estimate_2.hpp
/// @brief The report's fuel estimate 2 (section "Fuel Estimate 2"): no wind; the airspeed
/// over a step is the straight-line distance between the samples over dt, the bank is what
/// turns the recorded heading onto the track between the positions, and the thrust takes
/// that speed estimate to the next sample's recorded airspeed.
#include <vector>

#include "fuel_estimate.hpp"
#include "performance_params.hpp"
#include "recorded_sample.hpp"

namespace tma {

/// Estimate 2 over a recorded flight starting at mass m(1) = start_mass_kg. Per step k -> k+1:
///   d = |p1 - p0| (3-D),  v^ = d / dt,  gamma = asin((z1 - z0) / (dt v^)),
///   chi^ = atan2(y1 - y0, x1 - x0),  phi from dchi = chi^ - chi0 (SPEC C3),
///   T = m (v1 - v^) / dt + D(v^) + m g sin gamma,  m -= dt FF(T)   (report eq. FE2).
/// Its known weakness (report "Comparison Between Fuel Estimates"): a turn or a hold flown
/// within one interval shortens d, v^ falls far below the true airspeed and the thrust to
/// regain v1 is grossly over-estimated; a headwind or tailwind biases v^ likewise.
FuelEstimate fuel_estimate_2(const PerformanceParams& p, const std::vector<RecordedSample>& track,
                             real start_mass_kg, const FuelEstimateSettings& settings = {});

} // namespace tma
