#pragma once
/// @file localise.hpp
/// @brief Puts a track's points into the airport's model frame (SPEC C1/C2).
#include "adapters/geodesy/local_frame.hpp"
#include "track.hpp"

namespace tma::traffic {

/// Fills x/y (GeographicLib local Cartesian, LocalFrame::to_model), z (height above the
/// field; unknown where the altitude is) and the course `track_chi_rad` where the source
/// gives a true course (turned into the frame's axes, not just 90 - psi).
void localise(Track& track, const geodesy::LocalFrame& frame);

} // namespace tma::traffic
