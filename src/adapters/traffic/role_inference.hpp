#pragma once
/// @file role_inference.hpp
/// @brief Arrival or departure from the shape of a track, for sources without a flight record.
#include "track.hpp"

namespace tma::traffic {

/// From a localised track: an arrival ends near the airport and low but does not start
/// there; a departure starts there but does not end there. A track that does both (a local
/// flight, a calibration flight) or neither (an overflight) is Unknown.
/// "Near and low": within `near_airport_m` of the ARP and at most `low_height_m` above the field.
TrackRole infer_role_from_shape(const Track& track, double near_airport_m, double low_height_m);

/// Sets the role from the shape (RoleSource::TrackShape) when the track has none yet.
void fill_role_from_shape(Track& track, double near_airport_m, double low_height_m);

} // namespace tma::traffic
