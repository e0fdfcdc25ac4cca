#pragma once
/// @file kinematics.hpp
/// @brief Values a source does not give, derived from its positions, and the air data the
/// model flies on (true airspeed and air heading with the nominal wind).
#include "rejection_log.hpp"
#include "track.hpp"

namespace tma::traffic {

/// Interpolates unknown altitudes in time between the nearest measured ones (flag
/// kDerivedAltitude). Points before the first or after the last measured altitude cannot
/// be filled and are rejected (UnfilledAltitude). Needs localised points in time order.
void fill_altitude_gaps(Track& track, double field_elevation_m, RejectionLog& log);

/// Where a point has no course, ground speed or vertical rate, derives it from the
/// neighbouring positions (central difference; one-sided at the ends) and flags it. A point
/// that did not move keeps the course of the point before it, as a course from a zero
/// displacement is noise.
void derive_missing_kinematics(Track& track);

/// Air data from ground data: air velocity = ground velocity - wind (SPEC C4), so
/// heading_chi_rad is the direction the aircraft points and tas_mps its speed along the
/// flight path, sqrt(horizontal airspeed^2 + vertical rate^2). With no wind, heading equals
/// course and TAS the ground speed (plus the vertical part).
void compute_air_data(Track& track, double wind_u_mps, double wind_v_mps);

} // namespace tma::traffic
