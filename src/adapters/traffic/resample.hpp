#pragma once
/// @file resample.hpp
/// @brief A track at a fixed interval, for a replay at the service's update interval
/// (SPEC "Replay and accelerated clocks").
#include "track.hpp"

namespace tma::traffic {

struct ResampleSettings {
  double interval_s = 10;  ///< the model's dt (SPEC defaults)
  /// No points are made inside a gap between source points longer than this: a straight line
  /// over minutes of missing data would be invented traffic.
  double max_gap_s = 300;
};

/// Points at every multiple of `interval_s` since 1970 within the track's time span, so that
/// all flights of a data set share the same ticks; linear interpolation (track_interpolation.hpp,
/// headings on the circle). Throws std::invalid_argument for an interval that is not > 0.
Track resample(const Track& track, const ResampleSettings& settings);

} // namespace tma::traffic
