#pragma once
/// @file test_tracks.hpp
/// @brief Synthetic tracks in an airport's frame, for the cleaning, clipping and resampling tests.
#include <vector>

#include "adapters/geodesy/local_frame.hpp"
#include "adapters/traffic/track.hpp"

namespace tma::traffic::test {

/// A frame near SFO (the arithmetic must not depend on a frame at 0/0).
geodesy::LocalFrame test_frame();

/// A point at model-frame (x, y, z) at time t with the lat/lon/altitude a reader would give.
TrackPoint point_at(const geodesy::LocalFrame& frame, double t_s, double x_m, double y_m, double z_m);

/// A straight, level line from (x0, y0) at `speed_mps` along chi, one point every dt_s.
Track straight_track(const geodesy::LocalFrame& frame, double x0_m, double y0_m, double z_m, double chi_rad,
                     double speed_mps, double dt_s, int points);

} // namespace tma::traffic::test
