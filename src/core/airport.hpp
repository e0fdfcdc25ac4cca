#pragma once
/// @file airport.hpp
/// @brief An airport in the local frame: reference point, TMA radius, runways, and which
/// runway is in use for arrivals and for departures.
#include <string>
#include <vector>

#include "runway_frame.hpp"

namespace tma {

struct Runway {
  std::string name;           ///< e.g. "26L"
  real threshold_x_m = 0;     ///< landing threshold, local frame
  real threshold_y_m = 0;
  real landing_chi_rad = 0;   ///< heading flown on final, model convention (SPEC C2)
  real length_m = 3000;
  /// Frame for the landing envelope and flow field (SPEC C5).
  RunwayFrame frame() const { return make_runway_frame(threshold_x_m, threshold_y_m, landing_chi_rad); }
};

struct Airport {
  std::string name;
  double ref_lat_deg = 0;     ///< ARP, only used at the edges (geodesy)
  double ref_lon_deg = 0;
  double elevation_m = 0;
  real tma_radius_m = 30000;
  std::vector<Runway> runways;
  std::string arrival_runway;
  std::string departure_runway;

  /// The runway with this name; throws std::out_of_range naming it otherwise.
  const Runway& runway(const std::string& runway_name) const;
};

} // namespace tma
