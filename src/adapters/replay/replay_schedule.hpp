#pragma once
/// @file replay_schedule.hpp
/// @brief When a replay publishes what: its flights' samples and disposals merged into
/// frames in time order, and each frame's wall-clock offset at a clock rate.
#include <chrono>
#include <cstddef>
#include <vector>

#include "replay_flight.hpp"

namespace tma::replay {

struct SampleRef {
  std::size_t flight = 0;  ///< index into the plan's flights
  std::size_t sample = 0;  ///< index into that flight's samples
};

/// What is published at one recorded time: the samples first, then the disposals (a flight
/// is never in both: it is gone after its last sample).
struct ReplayFrame {
  double time_s = 0;
  std::vector<SampleRef> samples;   ///< in flight order
  std::vector<std::size_t> gone;    ///< flights disposed (replay_flight.hpp gone_at_s)
};

/// Every sample and disposal of `flights`, one frame per distinct time, in time order.
std::vector<ReplayFrame> schedule_replay(const std::vector<ReplayFlight>& flights);

/// The wall-clock offset of recorded time `time_s` from the replay's start at recorded time
/// `start_s`, at K = `rate` times real time. Offsets from one start (absolute deadlines) rather
/// than sleeps between frames, so the replay does not drift whatever each frame costs.
std::chrono::nanoseconds wall_offset(double time_s, double start_s, double rate);

} // namespace tma::replay
