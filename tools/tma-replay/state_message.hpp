#pragma once
/// @file state_message.hpp
/// @brief A replayed sample as the live feed's AircraftState (the same message tma-plant
/// sends): the flight's key, callsign, type and role, the recorded time, the model-frame
/// state and, for departures, the exit bearing the track shows as flight-plan intent.
#include "adapters/dds/messages.hpp"
#include "adapters/replay/replay_flight.hpp"

namespace tma::tools {

dds::StateMessage state_message(const replay::ReplayFlight& flight, const replay::ReplaySample& sample);

} // namespace tma::tools
