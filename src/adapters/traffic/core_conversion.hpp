#pragma once
/// @file core_conversion.hpp
/// @brief From cleaned track points to the core model's types.
#include <optional>

#include "core/aircraft_state.hpp"
#include "track.hpp"

namespace tma::traffic {

/// The core state of a cleaned point: position, TAS and air heading; `mass_kg` comes from
/// elsewhere (SPEC masses), as no recording carries it. Falls back to ground speed and course
/// where air data is unknown.
AircraftState to_aircraft_state(const TrackPoint& p, double mass_kg);

/// The core role; nothing for Unknown, as the core knows only the two roles and the caller
/// decides what such a flight is (skip it, or treat it as traffic to separate from).
std::optional<Role> to_core_role(TrackRole role);

} // namespace tma::traffic
