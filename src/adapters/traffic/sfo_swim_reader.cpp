#include "sfo_swim_reader.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sfo_swim_approach.hpp"
#include "source_units.hpp"
#include "swim_altitude.hpp"
#include "swim_geojson.hpp"

namespace tma::traffic {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using swim_geojson::common_length;
using swim_geojson::flat_coordinates;
using swim_geojson::parse_file;
using swim_geojson::read_position;
using swim_geojson::string_field;
using swim_geojson::take_member;

// A record file is "<digits>.geojson"; its companions add "-alt-swim-<kind>".
bool is_record_file(const fs::path& p) {
  if (p.extension() != ".geojson") return false;
  const std::string stem = p.stem().string();
  return !stem.empty() && std::all_of(stem.begin(), stem.end(), [](char c) { return c >= '0' && c <= '9'; });
}

fs::path companion(const fs::path& record_file, const std::string& kind) {
  return record_file.parent_path() / (record_file.stem().string() + "-alt-swim-" + kind + ".geojson");
}

// The ATC callsign is the ICAO airline code and number ("ASA340"); `sfomuseum:flight_number`
// lists it beside the IATA form ("AS340"), which `flysfo:flight_number` holds.
std::string callsign_of(const json& props) {
  const std::string icao_airline = string_field(props, "icao:airline");
  const auto list = props.find("sfomuseum:flight_number");
  if (!icao_airline.empty() && list != props.end() && list->is_array()) {
    for (const json& n : *list) {
      if (n.is_string() && n.get<std::string>().rfind(icao_airline, 0) == 0) return n.get<std::string>();
    }
  }
  return string_field(props, "flysfo:flight_number");
}

void read_path(const fs::path& path, Track& track, ReadResult& result) {
  std::optional<json> doc = parse_file(path, result);
  if (!doc) return;
  json props = take_member(*doc, "properties", json::value_t::object);
  const std::vector<const json*> coords = flat_coordinates(*doc);
  const json times = take_member(props, "swim:timestamps", json::value_t::array);
  const json altitudes = take_member(props, "swim:altitudes", json::value_t::array);
  const json speeds = take_member(props, "swim:speeds", json::value_t::array);
  const std::string file = path.string();
  const std::size_t n = common_length({coords.size(), times.size(), altitudes.size(), speeds.size()}, file, result);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string where = file + ": point " + std::to_string(i);
    TrackPoint p;
    if (!read_position(*coords[i], times[i], where, p, result.rejections)) continue;
    if (!altitudes[i].is_string()) {
      result.rejections.add(Reject::BadNumber, where + ": altitude is not a string");
      continue;
    }
    const SwimAltitude alt = parse_swim_altitude(altitudes[i].get<std::string>());
    if (alt.status == SwimAltitudeStatus::UnknownSuffix) {
      result.rejections.add(Reject::UnknownAltitudeSuffix,
                            where + ": altitude \"" + altitudes[i].get<std::string>() + "\" (allowed: nnn, nnnC, nnnT)");
      continue;
    }
    if (alt.status == SwimAltitudeStatus::BadNumber) {
      result.rejections.add(Reject::BadNumber, where + ": altitude \"" + altitudes[i].get<std::string>() + "\"");
      continue;
    }
    if (alt.status == SwimAltitudeStatus::Ok) p.altitude_msl_m = alt.altitude_ft * kFeetToMetres;
    if (speeds[i].is_number()) {
      p.ground_speed_mps = speeds[i].get<double>() * kKnotsToMps;
    } else if (!speeds[i].is_null()) {
      result.rejections.add(Reject::BadNumber, where + ": speed is not a number");
      continue;
    }
    track.points.push_back(p);
  }
}

} // namespace

void read_sfo_swim_flight(const fs::path& record_file, const SfoSwimOptions& options, ReadResult& result) {
  const fs::path path_file = companion(record_file, "path");
  if (!fs::exists(path_file)) {
    result.rejections.add(Reject::MissingTrackFile, record_file.string() + ": no " + path_file.filename().string());
    return;
  }
  std::optional<json> record = parse_file(record_file, result);
  if (!record) return;
  const json props = take_member(*record, "properties", json::value_t::object);

  Track track;
  track.flight_id = record_file.stem().string();
  track.callsign = callsign_of(props);
  track.icao_type = string_field(props, "icao:aircraft");
  track.source = path_file.string();
  const std::string event = string_field(props, "flysfo:event");
  if (event == "A" || event == "D") {
    track.role = event == "A" ? TrackRole::Arrival : TrackRole::Departure;
    track.role_source = RoleSource::FlightRecord;
  }
  read_path(path_file, track, result);
  const fs::path approach_file = companion(record_file, "approach");
  if (options.merge_approach && fs::exists(approach_file)) merge_swim_approach(approach_file, options, track, result);
  if (track.points.empty()) return;
  result.points += track.points.size();
  result.tracks.push_back(std::move(track));
}

ReadResult read_sfo_swim(const fs::path& dataset_dir, const SfoSwimOptions& options) {
  if (!fs::is_directory(dataset_dir)) {
    throw std::runtime_error(dataset_dir.string() + ": not a folder (expected an SFO SWIM data set)");
  }
  std::vector<fs::path> records;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dataset_dir)) {
    if (e.is_regular_file() && is_record_file(e.path())) records.push_back(e.path());
  }
  std::sort(records.begin(), records.end());
  ReadResult result;
  for (const fs::path& r : records) read_sfo_swim_flight(r, options, result);
  return result;
}

} // namespace tma::traffic
