#include "sfo_independent_count.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

namespace tma::traffic::test {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

} // namespace

double haversine_m(double lat1_deg, double lon1_deg, double lat2_deg, double lon2_deg) {
  const double dlat = (lat2_deg - lat1_deg) * kDeg, dlon = (lon2_deg - lon1_deg) * kDeg;
  const double h = std::pow(std::sin(dlat / 2), 2) +
                   std::cos(lat1_deg * kDeg) * std::cos(lat2_deg * kDeg) * std::pow(std::sin(dlon / 2), 2);
  return 2 * 6371008.8 * std::asin(std::sqrt(h));
}

std::vector<RawPoint> raw_path_points(const fs::path& path_file) {
  std::ifstream in(path_file);
  const nlohmann::json doc = nlohmann::json::parse(in);
  const auto& geom = doc.at("geometry");
  std::vector<nlohmann::json> coords;
  if (geom.at("type") == "MultiLineString") {
    for (const auto& line : geom.at("coordinates")) coords.insert(coords.end(), line.begin(), line.end());
  } else {
    coords.assign(geom.at("coordinates").begin(), geom.at("coordinates").end());
  }
  const auto& props = doc.at("properties");
  std::vector<RawPoint> out;
  for (std::size_t i = 0; i < coords.size(); ++i) {
    out.push_back({props.at("swim:timestamps").at(i).get<double>(), coords[i].at(1).get<double>(),
                   coords[i].at(0).get<double>(), props.at("swim:altitudes").at(i).get<std::string>()});
  }
  return out;
}

std::vector<RawEntry> raw_tma_entries(const fs::path& dataset_dir, double ref_lat_deg, double ref_lon_deg,
                                      double radius_m) {
  std::vector<RawEntry> entries;
  for (const auto& e : fs::recursive_directory_iterator(dataset_dir)) {
    const std::string name = e.path().filename().string();
    const std::string suffix = "-alt-swim-path.geojson";
    if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    const std::string id = name.substr(0, name.size() - suffix.size());
    std::ifstream rec_in(e.path().parent_path() / (id + ".geojson"));
    const nlohmann::json record = nlohmann::json::parse(rec_in);
    const std::vector<RawPoint> pts = raw_path_points(e.path());
    RawEntry entry{id, record.at("properties").value("flysfo:event", ""), 1e300, false, 0, false, 0};
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double d = haversine_m(ref_lat_deg, ref_lon_deg, pts[i].lat_deg, pts[i].lon_deg);
      entry.closest_m = std::min(entry.closest_m, d);
      if (d > radius_m || entry.enters) continue;
      entry.enters = true;
      entry.starts_inside = i == 0;
      entry.first_inside = i;
      entry.entry_time_s = pts[i].time_s;
      if (i > 0) {
        const double d0 = haversine_m(ref_lat_deg, ref_lon_deg, pts[i - 1].lat_deg, pts[i - 1].lon_deg);
        entry.entry_time_s = pts[i - 1].time_s + (d0 - radius_m) / (d0 - d) * (pts[i].time_s - pts[i - 1].time_s);
      }
    }
    entries.push_back(entry);
  }
  return entries;
}

} // namespace tma::traffic::test
