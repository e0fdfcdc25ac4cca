#pragma once
/// @file playback_feed.hpp
/// @brief Plays a finished run to the hub: one frame per step every dt / rate seconds of
/// wall time, on a drift-free clock, after the scene from its scenario.
#include <string>
#include <vector>

#include "adapters/display/display_frame.hpp"
#include "adapters/display/event_hub.hpp"
#include "display_options.hpp"
#include "service/stop_signal.hpp"

namespace tma::display {

struct PlaybackRun {
  std::string scene_json;
  std::vector<std::string> frame_json;  ///< step order
  double step_s = 10;                   ///< the run's dt
};

/// Reads the run and its scenario; throws naming the file of a problem.
PlaybackRun load_playback_run(const DisplayOptions& o);

/// Publishes the run's frames until the last (or forever with o.loop) or a stop request;
/// the caller has set the hub's scene (run.scene_json) first.
void play(const PlaybackRun& run, const DisplayOptions& o, EventHub& hub, service::StopSignal& stop);

} // namespace tma::display
