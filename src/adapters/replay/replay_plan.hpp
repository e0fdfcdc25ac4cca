#pragma once
/// @file replay_plan.hpp
/// @brief The flights a replay of a window publishes, each with its samples: the passages
/// in the TMA at some time in the window, sampled at the interval or as recorded, cut to the
/// window, converted to the model state with a mass estimate.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "adapters/traffic/tma_clip.hpp"
#include "replay_flight.hpp"
#include "replay_settings.hpp"

namespace tma::replay {

/// What planning left out, and why.
struct PlanCounts {
  std::size_t passages_in_window = 0;   ///< in the TMA at some time in the window
  std::size_t unknown_role = 0;         ///< neither arrival nor departure: the service knows only those
  std::size_t no_samples = 0;           ///< no sample in the window (e.g. inside a gap, or between ticks)
  std::size_t incomplete_samples = 0;   ///< a point without position, height, speed or heading: not published
  std::size_t shortened_ids = 0;        ///< flight ids too long for the feed (replay_ids.hpp)
  std::size_t cut_callsigns = 0;        ///< callsigns too long for the feed
  std::size_t samples = 0;              ///< samples planned
};

struct ReplayPlan {
  std::vector<ReplayFlight> flights;  ///< by entry time
  PlanCounts counts;
};

/// Mass estimate of a flight by ICAO type and role (replay_masses.hpp).
using MassOf = std::function<double(const std::string& icao_type, Role role)>;

/// Throws std::invalid_argument for an interval that is not > 0.
ReplayPlan plan_replay(const std::vector<traffic::TmaPassage>& passages, const ReplaySettings& settings,
                       const MassOf& mass_of);

/// The recorded or resampled points of a passage a replay would turn into samples, before
/// the window cut (exposed for tests that check the published values against them).
std::vector<traffic::TrackPoint> replay_points(const traffic::TmaPassage& passage, const ReplaySettings& settings);

} // namespace tma::replay
