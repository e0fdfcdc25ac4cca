#include "swim_geojson.hpp"

#include <algorithm>

#include "file_text.hpp"
#include "utc_time.hpp"

namespace tma::traffic::swim_geojson {

std::optional<json> parse_file(const std::filesystem::path& path, ReadResult& result) {
  FileText file;
  try {
    file = read_file_text(path);
  } catch (const std::exception& e) {
    result.rejections.add(Reject::UnreadableFile, e.what());
    return std::nullopt;
  }
  try {
    return json::parse(file.text);
  } catch (const json::parse_error& e) {
    result.rejections.add(Reject::UnreadableFile, path.string() + ":" +
                                                      std::to_string(line_of_offset(file.text, e.byte)) +
                                                      ": " + e.what());
    return std::nullopt;
  }
}

std::string string_field(const json& props, const char* key) {
  const auto it = props.find(key);
  return it != props.end() && it->is_string() ? it->get<std::string>() : std::string();
}

std::vector<const json*> flat_coordinates(const json& doc) {
  std::vector<const json*> out;
  const auto geom = doc.find("geometry");
  if (geom == doc.end() || !geom->is_object()) return out;
  const std::string type = string_field(*geom, "type");
  const auto coords = geom->find("coordinates");
  if (coords == geom->end() || !coords->is_array()) return out;
  if (type == "LineString") {
    for (const json& c : *coords) out.push_back(&c);
  } else if (type == "MultiLineString") {
    for (const json& line : *coords) {
      if (!line.is_array()) continue;
      for (const json& c : line) out.push_back(&c);
    }
  }
  return out;
}

json take_member(json& doc, const char* key, json::value_t kind) {
  const auto it = doc.find(key);
  if (it == doc.end() || it->type() != kind) return json(kind);
  return std::move(*it);
}

bool read_position(const json& coord, const json& time, const std::string& where, TrackPoint& p,
                   RejectionLog& log) {
  if (!coord.is_array() || coord.size() < 2 || !coord[0].is_number() || !coord[1].is_number()) {
    log.add(Reject::BadNumber, where + ": coordinates are not [lon, lat] numbers");
    return false;
  }
  if (!time.is_number() || !is_plausible_utc(time.get<double>())) {
    log.add(Reject::BadTime, where + ": timestamp " + time.dump() + " is not epoch seconds from 1970 to 2100");
    return false;
  }
  p.lon_deg = coord[0].get<double>();
  p.lat_deg = coord[1].get<double>();
  p.time_s = time.get<double>();
  if (p.lat_deg < -90 || p.lat_deg > 90 || p.lon_deg < -180 || p.lon_deg > 180) {
    log.add(Reject::CoordinateOutOfRange, where + ": lat " + std::to_string(p.lat_deg) + ", lon " +
                                              std::to_string(p.lon_deg));
    return false;
  }
  return true;
}

std::size_t common_length(std::initializer_list<std::size_t> sizes, const std::string& file, ReadResult& result) {
  const std::size_t lo = std::min(sizes), hi = std::max(sizes);
  result.records += hi;
  for (std::size_t i = lo; i < hi; ++i) {
    result.rejections.add(Reject::ArrayLengthMismatch,
                          file + ": point " + std::to_string(i) + ": arrays end at " + std::to_string(lo));
  }
  return lo;
}

} // namespace tma::traffic::swim_geojson
