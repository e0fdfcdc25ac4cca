#include "sfo_swim_approach.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "source_units.hpp"
#include "swim_geojson.hpp"

namespace tma::traffic {
namespace {

namespace fs = std::filesystem;
using swim_geojson::json;
using swim_geojson::common_length;
using swim_geojson::flat_coordinates;
using swim_geojson::parse_file;
using swim_geojson::read_position;
using swim_geojson::take_member;

// Reads the approach points (times corrected by the clock offset) into `out`.
void read_approach(const fs::path& path, const SfoSwimOptions& options, std::vector<TrackPoint>& out,
                   ReadResult& result) {
  std::optional<json> doc = parse_file(path, result);
  if (!doc) return;
  json props = take_member(*doc, "properties", json::value_t::object);
  const std::vector<const json*> coords = flat_coordinates(*doc);
  const json times = take_member(props, "swim:timestamps", json::value_t::array);
  const json elevations = take_member(props, "swim:elevations", json::value_t::array);
  const std::string file = path.string();
  const std::size_t n = common_length({coords.size(), times.size(), elevations.size()}, file, result);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string where = file + ": point " + std::to_string(i);
    TrackPoint p;
    if (!read_position(*coords[i], times[i], where, p, result.rejections)) continue;
    if (elevations[i].is_number()) {
      p.altitude_msl_m = elevations[i].get<double>() * kFeetToMetres;
    } else if (!elevations[i].is_null()) {
      result.rejections.add(Reject::BadNumber, where + ": elevation is not a number");
      continue;
    }
    p.time_s += options.approach_clock_offset_s;
    out.push_back(p);
  }
}

} // namespace

void merge_swim_approach(const fs::path& approach_file, const SfoSwimOptions& options, Track& track, ReadResult& result) {
  // Replace rather than interleave: the two are different surveillance sources, about 0.7 km
  // apart at equal times, and interleaving them would zig-zag the final approach.
  std::vector<TrackPoint> approach;
  read_approach(approach_file, options, approach, result);
  if (approach.empty() || track.points.empty()) return;
  const auto by_time = [](const TrackPoint& a, const TrackPoint& b) { return a.time_s < b.time_s; };
  const double a0 = std::min_element(approach.begin(), approach.end(), by_time)->time_s;
  const double a1 = std::max_element(approach.begin(), approach.end(), by_time)->time_s;
  const double path_end = std::max_element(track.points.begin(), track.points.end(), by_time)->time_s;
  if (std::fabs(a1 - path_end) > options.approach_max_end_mismatch_s) {
    result.rejections.add(Reject::ApproachTimeMismatch,
                          approach_file.string() + ": ends " + std::to_string(a1 - path_end) +
                              " s from its track's end (allowed " + std::to_string(options.approach_max_end_mismatch_s) + ")");
    return;
  }
  const auto inside = [&](const TrackPoint& p) { return p.time_s >= a0 && p.time_s <= a1; };
  track.points.erase(std::remove_if(track.points.begin(), track.points.end(), inside), track.points.end());
  track.points.insert(track.points.end(), approach.begin(), approach.end());
}

} // namespace tma::traffic
