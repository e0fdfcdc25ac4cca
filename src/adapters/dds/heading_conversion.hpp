#pragma once
/// @file heading_conversion.hpp
/// @brief Compass headings and bearings (degrees clockwise from true north, [0, 360), what
/// surveillance data and displays use) to and from the model heading chi (float radians CCW
/// from east, SPEC C2). Done in double with a wrap interval chosen around the float range of
/// chi, so headings that config files produce (bearings in whole or decimal degrees) come
/// back as the same float; a heading that must survive exactly (the model state) travels as
/// chi itself (AircraftState.local_state.chi_rad).
#include "core/constants.hpp"

namespace tma::dds {

/// chi (radians, model convention) to a compass heading in [0, 360) degrees.
double chi_to_compass_deg(real chi_rad);

/// A compass heading in degrees (any finite value) to chi in radians, within a hair of
/// [-pi, pi). Non-finite input gives NaN.
real compass_deg_to_chi(double heading_deg);

} // namespace tma::dds
