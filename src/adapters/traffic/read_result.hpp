#pragma once
/// @file read_result.hpp
/// @brief What a reader returns: the tracks, how many point records it saw, and what it
/// rejected.
#include <cstddef>
#include <vector>

#include "rejection_log.hpp"
#include "track.hpp"

namespace tma::traffic {

struct ReadResult {
  std::vector<Track> tracks;
  std::size_t records = 0;  ///< point records seen, accepted or not
  std::size_t points = 0;   ///< points in `tracks`
  RejectionLog rejections;
};

} // namespace tma::traffic
