#pragma once
/// @file swim_geojson.hpp
/// @brief Pieces shared by the readers of the SFO SWIM GeoJSON files (path and approach):
/// a whole file parsed with its failure counted, members taken out safely, one point's
/// position and time. Internal to the traffic library (nlohmann-json stays private).
#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "read_result.hpp"

namespace tma::traffic::swim_geojson {

using nlohmann::json;

/// Parses a whole JSON file; on failure counts it (UnreadableFile), naming the file and line.
std::optional<json> parse_file(const std::filesystem::path& path, ReadResult& result);

/// A string member, "" when absent or not a string.
std::string string_field(const json& object, const char* key);

/// LineString or MultiLineString coordinates as one list (a few SFO tracks are Multi).
std::vector<const json*> flat_coordinates(const json& feature);

/// Moves a member out of a parsed document we own; an absent member or one of the wrong kind
/// comes back empty, so a malformed file reads as one without points rather than throwing.
json take_member(json& doc, const char* key, json::value_t kind);

/// Position and time of one point; false (counted in `log`) when they are unusable.
bool read_position(const json& coord, const json& time, const std::string& where, TrackPoint& p,
                   RejectionLog& log);

/// Length of the shortest of the parallel arrays; the entries past it are counted
/// (ArrayLengthMismatch) and all of them added to `result.records`.
std::size_t common_length(std::initializer_list<std::size_t> sizes, const std::string& file, ReadResult& result);

} // namespace tma::traffic::swim_geojson
