#pragma once
/// @file passage_csv.hpp
/// @brief TMA passages as CSV, one row per flight: what a replay of the window will contain.
#include <ostream>
#include <vector>

#include "tma_clip.hpp"

namespace tma::traffic {

/// Header and rows: flight_id, callsign, role, role_source, icao_type, entry/exit times (ISO
/// UTC and epoch s), starts/ends_inside, the entry state (lat/lon deg, x/y/z m, TAS m/s,
/// compass heading deg) and the number of points. Fields are quoted where they need it.
void write_passages_csv(std::ostream& out, const std::vector<TmaPassage>& passages);

} // namespace tma::traffic
