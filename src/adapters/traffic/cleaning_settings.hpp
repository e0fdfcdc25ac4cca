#pragma once
/// @file cleaning_settings.hpp
/// @brief The settings of track cleaning, with their units and why they have their defaults.
#include <cstddef>

namespace tma::traffic {

struct CleaningSettings {
  // Plausibility (jump_filter.hpp).
  /// Fastest ground speed accepted between two points: about 780 kt, above a subsonic
  /// airliner's ground speed in a strong jet-stream tailwind.
  double max_ground_speed_mps = 400;
  /// Fastest vertical rate accepted between two points: about 11,800 ft/min, beyond an
  /// emergency descent.
  double max_vertical_rate_mps = 60;
  /// Allowance per point for position resolution and noise: a jump is judged on the distance
  /// less twice this. Oceanic SWIM positions are rounded to 1 arc-minute (1.8 km), so
  /// interleaved reports there still show as jumps over a few seconds and are rejected.
  double position_noise_m = 100;
  /// Allowance per point for altitude resolution: SWIM rounds to 100 ft.
  double altitude_noise_m = 60;
  /// How far back (in points) a point may link to the last plausible one: a spike or a run of
  /// bad fixes up to this long is bridged (jump_filter.hpp).
  std::size_t link_window = 10;
  double min_altitude_msl_m = -500;    ///< below the Dead Sea shore is a unit or sign error
  double max_altitude_msl_m = 20000;   ///< above any airliner's ceiling (about 13 km)

  // Wind for true airspeed (kinematics.hpp), SPEC C4: u east, v north.
  double wind_u_mps = 0;
  double wind_v_mps = 0;

  // Role from the track's shape, when the flight record gives none (role_inference.hpp).
  /// A track end this close to the ARP...
  double role_near_airport_m = 15000;
  /// ...and this low above the field is on the airport's approach or climb-out.
  double role_low_height_m = 1500;

  /// Tracks with fewer points left are dropped (counted): a course needs two.
  std::size_t min_points = 2;
};

} // namespace tma::traffic
