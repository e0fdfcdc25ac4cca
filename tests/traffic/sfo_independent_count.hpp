#pragma once
/// @file sfo_independent_count.hpp
/// @brief TMA entries of the SFO day computed straight from the raw GeoJSON with a different
/// method from the library's (no reader, no cleaning, no local frame): great-circle
/// (haversine, spherical Earth) distance to the ARP, and the entry time interpolated in that
/// distance between the last raw point outside and the first inside.
#include <filesystem>
#include <string>
#include <vector>

namespace tma::traffic::test {

struct RawEntry {
  std::string flight_id;
  std::string event;        ///< "A" or "D" from the flight record
  double closest_m = 0;     ///< the raw track's closest point to the ARP
  bool enters = false;      ///< closest_m <= radius_m
  double entry_time_s = 0;  ///< valid when `enters`
  bool starts_inside = false;
  std::size_t first_inside = 0;  ///< index of the first raw point inside (flattened geometry)
};

/// Haversine distance on a sphere of the IUGG mean radius, 6,371,008.8 m.
double haversine_m(double lat1_deg, double lon1_deg, double lat2_deg, double lon2_deg);

/// One entry per flight with a track file; `enters` when the raw track comes within
/// `radius_m` of (lat, lon).
std::vector<RawEntry> raw_tma_entries(const std::filesystem::path& dataset_dir, double ref_lat_deg, double ref_lon_deg,
                                      double radius_m);

/// The raw points of one flight's path file: (time, lat, lon, altitude string).
struct RawPoint {
  double time_s;
  double lat_deg;
  double lon_deg;
  std::string altitude;
};
std::vector<RawPoint> raw_path_points(const std::filesystem::path& path_file);

} // namespace tma::traffic::test
