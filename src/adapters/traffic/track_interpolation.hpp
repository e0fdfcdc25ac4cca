#pragma once
/// @file track_interpolation.hpp
/// @brief A point between two points of a track, for clipping and resampling.
#include "track.hpp"

namespace tma::traffic {

/// Linear interpolation of every value at fraction `s` in [0, 1] from `a` to `b`; angles
/// (course, heading) along the shorter arc, so 350 deg and 10 deg give 0, not 180. An
/// unknown value at either end stays unknown. Latitude and longitude are interpolated
/// linearly too: between points of a track (a few km apart) that departs from the straight
/// line in the local frame by about a metre. The result is flagged kInterpolated.
TrackPoint interpolate(const TrackPoint& a, const TrackPoint& b, double s);

/// The point at `time_s` between a and b (a.time_s <= time_s <= b.time_s, a.time_s < b.time_s).
TrackPoint interpolate_at(const TrackPoint& a, const TrackPoint& b, double time_s);

} // namespace tma::traffic
