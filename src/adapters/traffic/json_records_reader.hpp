#pragma once
/// @file json_records_reader.hpp
/// @brief Reader of flat JSON position records (a JSON array or JSON Lines, gzip or plain),
/// as exported by xoolive/traffic: one object per point, keyed by aircraft address.
#include <filesystem>
#include <string>

#include "read_result.hpp"
#include "source_units.hpp"

namespace tma::traffic {

/// Keys of a record. An empty key means records have no such value.
struct JsonRecordFormat {
  std::string flight_id_key = "icao24";        ///< required
  std::string time_key = "timestamp";          ///< required
  std::string lat_key = "latitude";            ///< required, degrees
  std::string lon_key = "longitude";           ///< required, degrees
  std::string altitude_key = "altitude";       ///< above mean sea level
  std::string ground_speed_key = "groundspeed";
  std::string track_key = "track";             ///< degrees clockwise from true north
  std::string vertical_rate_key = "vertical_rate";
  std::string callsign_key = "callsign";
  std::string icao_type_key;
  TimeEncoding time_encoding = TimeEncoding::EpochMilliseconds;
  AltitudeUnit altitude_unit = AltitudeUnit::Feet;
  SpeedUnit speed_unit = SpeedUnit::Knots;
  VerticalRateUnit vertical_rate_unit = VerticalRateUnit::FeetPerMinute;
  /// An aircraft address covers all its flights of a day: a gap longer than this starts a
  /// new flight (TrackBuilder::finish). 0 keeps one track per address.
  double split_gap_s = 1800;
};

/// The Gatwick calibration flight `egkk-calibration-2019-02-28/london_gatwick.json.gz`.
/// Its `track` is not usable: the values lie in [-128, 127], a course wrapped into a signed
/// byte (258 deg on the westerly runway reads as 2), so the course is derived from positions.
JsonRecordFormat egkk_calibration_format();

/// Reads a records file. Throws std::runtime_error naming the file when it cannot be opened;
/// a record that is cut, not valid JSON, or lacks a required value is counted with its
/// index and line and skipped.
ReadResult read_json_records(const std::filesystem::path& file, const JsonRecordFormat& format);

} // namespace tma::traffic
