#pragma once
/// @file sfo_swim_approach.hpp
/// @brief The optional final-approach files of the SFO SWIM data set, merged into a track.
#include <filesystem>

#include "read_result.hpp"
#include "sfo_swim_reader.hpp"

namespace tma::traffic {

/// Reads `<id>-alt-swim-approach.geojson` (times corrected by options.approach_clock_offset_s)
/// and puts its points in place of the track's points over the approach's time span. An
/// approach that does not end near the track's end is counted (ApproachTimeMismatch) and
/// left out.
void merge_swim_approach(const std::filesystem::path& approach_file, const SfoSwimOptions& options, Track& track,
                         ReadResult& result);

} // namespace tma::traffic
