#pragma once
/// @file fuel_estimate_3.hpp
/// @brief A third fuel estimate that uses the whole track, to judge the report's two
/// against: the recorded height, airspeed, heading and position are smoothed (optional
/// local linear regression) and joined by monotone cubic curves (pchip.hpp), the curves are
/// sampled at a short sub-step, and estimate 1's inverse model is flown along that dense
/// track. Between two recorded samples the model then sees the change of height, speed and
/// drag as it happens, rather than the whole interval's change at the first sample's state
/// (estimate 1's forward difference at 60 s), while the energy the step must supply is the same.
#include <vector>

#include "fuel_estimate.hpp"
#include "performance_params.hpp"
#include "recorded_sample.hpp"

namespace tma {

struct FuelEstimate3Settings {
  FuelEstimateSettings step;           ///< thrust clipping, gaps, minimum speed
  double substep_s = 2.0;              ///< model step along the curves
  /// Half-window of the smoothing before the curves are fitted; 0 joins the samples as they
  /// are (clean data, e.g. a flight recorder); about 2 sample intervals for ADS-B heights in
  /// 100 ft steps.
  double smoothing_half_window_s = 0.0;
};

/// Estimate 3 over a recorded flight starting at start_mass_kg. Runs of usable samples
/// (fuel_step.hpp's usable_step) are curved separately; a gap or unusable pair between runs
/// burns nothing and is counted in rejected_steps. The steps returned are the sub-steps.
FuelEstimate fuel_estimate_3(const PerformanceParams& p, const std::vector<RecordedSample>& track,
                             real start_mass_kg, const FuelEstimate3Settings& settings = {});

} // namespace tma
