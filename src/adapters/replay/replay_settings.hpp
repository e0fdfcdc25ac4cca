#pragma once
/// @file replay_settings.hpp
/// @brief What a replay publishes and how often.
#include <cstddef>

#include "adapters/traffic/passage_window.hpp"

namespace tma::replay {

enum class ReplaySampling {
  /// Every flight at every multiple of the interval (linear interpolation between recorded
  /// points): what the service expects, one state per aircraft per update (SPEC "Replay and
  /// accelerated clocks").
  Interval,
  /// The recorded points as they are (about 60 s apart for SWIM): the service's staleness
  /// limit must then be above the sampling, or aircraft drop out between samples.
  Recorded,
};

struct ReplaySettings {
  traffic::TimeWindow window;  ///< flights in the TMA at some time in it; samples within it
  ReplaySampling sampling = ReplaySampling::Interval;
  double interval_s = 10;      ///< the service's update interval (its mpc.dt_s)
  /// Interval sampling: no samples are made across a gap between recorded points longer than
  /// this (traffic::ResampleSettings::max_gap_s): the flight is silent there, as it was.
  double max_gap_s = 300;
  std::size_t id_chars = 11;       ///< bounds of the feed's id (the IDL aircraft key) and callsign strings
  std::size_t callsign_chars = 8;
};

} // namespace tma::replay
