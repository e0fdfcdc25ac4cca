#pragma once
/// @file runway_use.hpp
/// @brief Which runway ends a recorded window used: each arrival's last point near the
/// airport and each departure's first point are matched to the runway end whose extended
/// centreline they are on (heading within a tolerance, smallest cross-track distance); the
/// end with most flights is the one in use. The closed-loop model has one arrival and one
/// departure runway, so a window that used two parallels is flown on the busier one.
#include <map>
#include <string>
#include <vector>

#include "adapters/traffic/tma_clip.hpp"
#include "core/airport.hpp"

namespace tma::refly {

struct RunwayMatchSettings {
  double max_heading_error_deg = 30;  ///< course against the runway end's landing heading
  double max_cross_track_m = 1500;    ///< from the extended centreline
  double max_distance_m = 20000;      ///< the point from the runway end's threshold
};

/// The runway end a point is on, "" when none fits. `arrival`: a point on final (before the
/// threshold); else a point after take-off (beyond the threshold, in the landing direction).
std::string runway_end_of(const Airport& airport, const traffic::TrackPoint& point, bool arrival,
                          const RunwayMatchSettings& settings = {});

struct RunwayUse {
  std::map<std::string, int> arrivals;    ///< flights per runway end
  std::map<std::string, int> departures;
  int arrivals_unmatched = 0;             ///< arrivals ending inside with no runway end matched
  int departures_unmatched = 0;
};

/// Counts the runway ends of the passages: arrivals that end inside the TMA (their last
/// point), departures that start inside it (their first point).
RunwayUse count_runway_use(const Airport& airport, const std::vector<const traffic::TmaPassage*>& passages,
                           const RunwayMatchSettings& settings = {});

/// The runway in use for one role: `requested` when given, else the end with most flights in
/// `counts` (ties: the name first in order), else `fallback` (the airport file's). `why`
/// receives how it was chosen, for the output.
std::string choose_runway(const std::string& requested, const std::map<std::string, int>& counts,
                          const std::string& fallback, std::string& why);

} // namespace tma::refly
