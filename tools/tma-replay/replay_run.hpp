#pragma once
/// @file replay_run.hpp
/// @brief tma-replay's loop: publishes each frame of the schedule at its absolute wall-clock
/// deadline (start + (t - t0) / K on the steady clock, so it never drifts), disposes flights
/// as they leave, and at the end (or on a stop request) disposes every flight still
/// published, so a service drops them at once rather than after its staleness limit.
#include <vector>

#include "adapters/replay/replay_plan.hpp"
#include "adapters/replay/replay_schedule.hpp"
#include "adapters/replay/replay_summary.hpp"
#include "progress_bar.hpp"
#include "replay_feed.hpp"
#include "service/stop_signal.hpp"

namespace tma::tools {

struct RunClock {
  double start_s = 0;  ///< recorded time at the replay's wall-clock start
  double rate = 1.0;   ///< K
};

replay::PublishCounts run_replay(const replay::ReplayPlan& plan, const std::vector<replay::ReplayFrame>& frames,
                                 const RunClock& clock, ReplayFeed& feed, service::StopSignal& stop,
                                 ProgressBar& progress);

} // namespace tma::tools
