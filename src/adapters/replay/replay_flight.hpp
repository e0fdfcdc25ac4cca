#pragma once
/// @file replay_flight.hpp
/// @brief One flight as a replay publishes it: identity within the bounds of the live feed,
/// the core role, and its samples in the model frame with their recorded time.
#include <limits>
#include <string>
#include <vector>

#include "core/aircraft_state.hpp"

namespace tma::replay {

/// One sample of one flight.
struct ReplaySample {
  /// Time of applicability: the recording's UTC, seconds since 1970. A replay keeps the
  /// recorded time (never the wall clock), so its samples carry the day's real times at any
  /// rate; the service only compares sample times with each other.
  double time_s = 0;
  AircraftState state;          ///< local frame of the airport, TAS, air heading, mass estimate
  double lat_deg = 0;
  double lon_deg = 0;
  double altitude_msl_m = 0;
  double vertical_rate_mps = 0;  ///< 0 when the source and cleaning give none
  bool interpolated = false;     ///< made between recorded points (resampling, TMA boundary)
};

struct ReplayFlight {
  std::string flight_id;  ///< as in the data set
  std::string id;         ///< key on the live feed: flight_id, shortened when it is too long (replay_ids.hpp)
  std::string callsign;   ///< cut to the feed's bound
  std::string icao_type;
  Role role = Role::Arrival;
  /// Departures that leave the TMA: the model heading (CCW from east) of the point where the
  /// track left it, seen from the ARP; the departure cost's desired bearing. NaN otherwise
  /// (the service then uses the runway heading).
  double exit_bearing_chi_rad = std::numeric_limits<double>::quiet_NaN();
  double entry_time_s = 0;  ///< TMA entry (or the track's start inside)
  double exit_time_s = 0;   ///< TMA exit (or the track's end inside)
  /// When the feed stops reporting it and the replay disposes it: at interval sampling the
  /// tick after its last sample, at the recorded sampling its exit time; never after the
  /// window's end.
  double gone_at_s = 0;
  std::vector<ReplaySample> samples;  ///< in time order, all within the window
};

} // namespace tma::replay
