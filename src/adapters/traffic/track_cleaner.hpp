#pragma once
/// @file track_cleaner.hpp
/// @brief The whole cleaning of a read track, in order: time order and duplicates, the
/// airport's frame, plausibility, altitude gaps, derived course / speed / vertical rate, air
/// data with the nominal wind, and the role from the shape where the record gives none.
#include <vector>

#include "adapters/geodesy/local_frame.hpp"
#include "cleaning_settings.hpp"
#include "rejection_log.hpp"
#include "track.hpp"

namespace tma::traffic {

/// Cleans one track in place. Returns false when fewer than `settings.min_points` points are
/// left (counted as TooFewPoints): the caller drops the track.
bool clean_track(Track& track, const geodesy::LocalFrame& frame, const CleaningSettings& settings,
                 RejectionLog& log);

/// Cleans every track and removes the ones clean_track rejects.
void clean_tracks(std::vector<Track>& tracks, const geodesy::LocalFrame& frame, const CleaningSettings& settings,
                  RejectionLog& log);

} // namespace tma::traffic
