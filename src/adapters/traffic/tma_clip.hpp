#pragma once
/// @file tma_clip.hpp
/// @brief The part of a track inside the TMA circle (SPEC C5: centred on the ARP), with the
/// times and states where the flight crossed its boundary.
#include <optional>

#include "track.hpp"

namespace tma::traffic {

struct TmaPassage {
  /// The points from entry to exit; the boundary points are interpolated onto the circle.
  /// A flight that steps out and back in between keeps those points: it stays one flight
  /// of the picture rather than two.
  Track track;
  double entry_time_s = 0;
  double exit_time_s = 0;
  TrackPoint entry;            ///< state at entry (on the circle, or the first point)
  TrackPoint exit;             ///< state at exit (on the circle, or the last point)
  bool starts_inside = false;  ///< the track begins inside (a departure): entry is its first point
  bool ends_inside = false;    ///< the track ends inside (an arrival landing): exit is its last point
};

/// Clips a localised, cleaned track to the horizontal circle of `radius_m` about the ARP.
/// Crossings are where the straight segment between two points meets the circle, the same
/// straight-line motion resampling uses. Nothing when no point is inside.
std::optional<TmaPassage> clip_to_tma(const Track& track, double radius_m);

} // namespace tma::traffic
