#pragma once
/// @file ourairports.hpp
/// @brief A core Airport (reference point, runways in the local frame, runways in use) from
/// OurAirports' runways.csv (shared/data/airports/ourairports-runways.csv).
#include <filesystem>
#include <optional>
#include <string>

#include "core/airport.hpp"

namespace tma::traffic {

struct AirportOptions {
  std::string arrival_runway;    ///< runway end in use for landing, e.g. "28L" ("" = the first end listed)
  std::string departure_runway;  ///< runway end in use for take-off, e.g. "1R" ("" = the first end listed)
  double tma_radius_m = 30000;   ///< SPEC defaults
  /// The ARP to use instead of the one computed from the runways, e.g. from
  /// openap/nav/airports.csv or the AIP.
  std::optional<double> ref_lat_deg;
  std::optional<double> ref_lon_deg;
  std::optional<double> elevation_m;
};

/// The airport with this ICAO code. Each open runway gives two ends (e.g. "10L" and "28R"),
/// each a core Runway: the landing threshold (moved along the runway by the displaced
/// threshold distance), the landing heading chi from the end's coordinates in the local
/// frame, and the length from the threshold to the far end (the distance a departure from
/// that end has before it lifts off over the far end, SPEC departure start).
/// Unless set in `options`, the ARP is the mean of the runway ends and the field elevation
/// the highest runway end (ICAO: the highest point of the landing area).
/// Throws std::runtime_error naming the file and code when the airport has no runway with
/// coordinates, and naming the runway and the ends there are when a runway in use is unknown.
Airport load_ourairports_airport(const std::filesystem::path& runways_csv, const std::string& icao,
                                 const AirportOptions& options = {});

} // namespace tma::traffic
