#pragma once
/// @file track_builder.hpp
/// @brief Groups point records that arrive in any order into one track per flight id, for
/// the readers of flat record files (CSV, JSON records).
#include <string>
#include <unordered_map>
#include <vector>

#include "track.hpp"

namespace tma::traffic {

class TrackBuilder {
 public:
  /// The track of `flight_id`, created (with `source` recorded) on first use.
  Track& track(const std::string& flight_id, const std::string& source);

  /// The tracks in order of first appearance. With split_gap_s > 0, a track whose points
  /// (in time order) have a gap longer than that is cut there into flights named
  /// "<id>#2", "<id>#3"...: record files keyed by aircraft address (ICAO24) hold every
  /// flight of that aircraft on the day.
  std::vector<Track> finish(double split_gap_s = 0) &&;

 private:
  std::vector<Track> tracks_;
  std::unordered_map<std::string, std::size_t> index_;
};

} // namespace tma::traffic
