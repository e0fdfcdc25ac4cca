#pragma once
/// @file common_instant.hpp
/// @brief The optimiser plans every aircraft from one instant (issue 22). A sample that
/// reached the service after the update took the picture (a source late in its cycle, a
/// states reader busy with a flood) leaves its aircraft at the previous cycle, an update
/// interval behind the others: planned from there, its first advised control is flown a step
/// late and its predicted separation is off by the distance flown meanwhile (1.3 km at
/// 130 m/s and 10 s). Such a track is flown on to the newest sample's time, as a
/// surveillance tracker extrapolates a track between plots; the service flies it with the
/// model (AdvisoryBuilder::dead_reckoned: along its last solved plan, as an aircraft that
/// follows its advice flies, or "hold heading, altitude and speed" without one, in the
/// forecast wind). Coasting tracks (Track::coasting) are moved the same way.
#include <cstddef>
#include <functional>
#include <vector>

#include "traffic_picture.hpp"

namespace tma::service {

/// The state of a track `gap_s` seconds after its sample.
using FlyOn = std::function<AircraftState(const Track& t, double gap_s)>;

/// Moves every track older than the newest one in `tracks` to the newest one's time (at
/// most `max_gap_s` forward: an older track is moved that far) with `fly`. Returns how
/// many moved.
std::size_t bring_to_common_instant(std::vector<Track>& tracks, double max_gap_s, const FlyOn& fly);

}  // namespace tma::service
