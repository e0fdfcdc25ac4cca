#pragma once
/// @file state_conversion.hpp
/// @brief AircraftState sample <-> StateMessage. Model quantities (float) travel as doubles
/// and come back bit for bit, the heading as the local chi (the compass heading_deg is
/// filled for displays, and used when a source gives no local heading).
#include <string>

#include "messages.hpp"
#include "tma_idl/aircraft_state.h"

namespace tma::dds {

/// Empty when the message fits the IDL bounds, else what does not (e.g. "id 'X' has 20
/// characters, at most 16"). fixed strings would truncate silently: check first.
std::string check_bounds(const StateMessage& m);

/// Precondition: check_bounds(m) is empty.
tma_idl::AircraftState to_idl(const StateMessage& m);

/// Never fails: values are checked by the traffic picture, not here (a NaN stays a NaN; an
/// unknown role keeps its code in role_code).
StateMessage from_idl(const tma_idl::AircraftState& s);

} // namespace tma::dds
