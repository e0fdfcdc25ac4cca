#pragma once
/// @file playback.hpp
/// @brief A finished tma-sim run (results.json and trajectory.csv, src/adapters/output) as
/// the display's frames, one per plant step. A run keeps no advisories, so each aircraft's
/// predicted track is its state flown straight on over the horizon (dead reckoning, said so
/// on the page) and the conflict lines are between those; ground speed and vertical rate
/// come from successive positions.
#include <string>
#include <vector>

#include "adapters/output/sim_report_reader.hpp"
#include "core/model_settings.hpp"
#include "display_frame.hpp"

namespace tma::display {

struct PlaybackSettings {
  SeparationMinima minima;  ///< of the run's solver profile
  int horizon_steps = 6;    ///< predicted points per aircraft
};

/// The frames of a run in step order; `results` gives each aircraft's type and role. An
/// aircraft in the trajectory but not in the results is shown as an arrival of unknown
/// type (the display shows what it has; tma-plot is the strict reader).
std::vector<DisplayFrame> playback_frames(const output::RunResults& results, const std::vector<TrajectoryRow>& rows,
                                          const PlaybackSettings& settings);

/// Reads <run_dir>/results.json and <run_dir>/trajectory.csv; throws std::runtime_error
/// naming the file (and line or key) of a problem.
std::vector<DisplayFrame> load_playback(const std::string& run_dir, const PlaybackSettings& settings,
                                        output::RunResults* results_out = nullptr);

} // namespace tma::display
