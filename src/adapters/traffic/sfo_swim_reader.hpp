#pragma once
/// @file sfo_swim_reader.hpp
/// @brief Reader of the SFO Museum / FAA SWIM flight files (shared/data/README.md, "SFO SWIM
/// format"): each flight record `<id>.geojson` joined with its track `<id>-alt-swim-path.geojson`.
#include <filesystem>

#include "read_result.hpp"

namespace tma::traffic {

struct SfoSwimOptions {
  /// Where a flight has `<id>-alt-swim-approach.geojson` (about 4 s sampling on final, with
  /// elevations and no speeds), use its points instead of the path's over its time span.
  /// Off by default: the path alone is the source of the day's counts.
  bool merge_approach = false;
  /// Added to the approach timestamps. In the SFO day they are US Pacific Standard Time
  /// written as epoch seconds: every approach ends 8 h minus about 2 min before its path
  /// (checked on all 79), and with 8 h added the two agree in position to a median 0.7 km.
  double approach_clock_offset_s = 8 * 3600;
  /// An approach that, after the offset, does not end within this long of its path's end is
  /// not merged (counted as ApproachTimeMismatch): three in the SFO day are a day off.
  double approach_max_end_mismatch_s = 900;
};

/// Reads every flight record under `dataset_dir` (searched recursively), in file-name order.
/// Flight id: the record's id (file stem); callsign: the ICAO form of the flight number
/// (e.g. "ASA340"); type: `icao:aircraft`; role: `flysfo:event` (A/D).
/// Throws std::runtime_error when `dataset_dir` is not a folder. A file that cannot be read
/// or parsed, a flight without a track, and each bad point are counted in the result's
/// rejections with the file and point index, and the rest is read.
ReadResult read_sfo_swim(const std::filesystem::path& dataset_dir, const SfoSwimOptions& options = {});

/// Reads one flight (its record file; the track file is found beside it) into `result`.
void read_sfo_swim_flight(const std::filesystem::path& record_file, const SfoSwimOptions& options,
                          ReadResult& result);

} // namespace tma::traffic
