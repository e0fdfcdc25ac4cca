#pragma once
/// @file core_conversion.hpp
/// @brief From cleaned track points to the core model's types.
#include <optional>
#include <vector>

#include "core/aircraft_state.hpp"
#include "core/recorded_sample.hpp"
#include "track.hpp"

namespace tma::traffic {

/// The core state of a cleaned point: position, TAS and air heading; `mass_kg` comes from
/// elsewhere (SPEC masses), as no recording carries it. Falls back to ground speed and course
/// where air data is unknown.
AircraftState to_aircraft_state(const TrackPoint& p, double mass_kg);

/// A cleaned track as the fuel estimates' recorded samples (core/recorded_sample.hpp), one
/// per point, clean configuration. A point with an unknown value is kept (as NaN): the
/// estimates reject and count the steps next to it.
std::vector<RecordedSample> to_recorded_samples(const Track& track);

/// The core role; nothing for Unknown, as the core knows only the two roles and the caller
/// decides what such a flight is (skip it, or treat it as traffic to separate from).
std::optional<Role> to_core_role(TrackRole role);

} // namespace tma::traffic
