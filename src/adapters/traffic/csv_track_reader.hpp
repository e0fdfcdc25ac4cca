#pragma once
/// @file csv_track_reader.hpp
/// @brief A CSV reader of position records with configurable column names and units, one
/// row per point, any number of flights per file, plus an optional per-flight table.
#include <filesystem>
#include <string>
#include <vector>

#include "read_result.hpp"
#include "source_units.hpp"

namespace tma::traffic {

/// Column names of a position file. An empty name means the file has no such column.
struct CsvTrackFormat {
  char delimiter = ',';
  std::string flight_id_column = "flight_id";       ///< required
  std::string time_column = "timestamp";            ///< required
  std::string lat_column = "latitude";              ///< required, degrees
  std::string lon_column = "longitude";             ///< required, degrees
  std::string altitude_column = "altitude";         ///< above mean sea level
  std::string ground_speed_column;
  std::string track_column;                         ///< degrees clockwise from true north
  std::string vertical_rate_column;
  std::string callsign_column;
  std::string icao_type_column;
  TimeEncoding time_encoding = TimeEncoding::Iso8601;
  AltitudeUnit altitude_unit = AltitudeUnit::Feet;
  SpeedUnit speed_unit = SpeedUnit::Knots;
  VerticalRateUnit vertical_rate_unit = VerticalRateUnit::FeetPerMinute;
  /// Cells that mean "not given" (exact match after trimming blanks). A missing optional
  /// value leaves the point's field unknown; a missing required one rejects the row.
  std::vector<std::string> missing_values{"", "NA", "N/A", "null"};
};

/// The Heathrow file `egll-trrrj-2017-08-02/egll-positions-rt.csv` (euctrl-pru/trrrj):
/// ISO times, altitude ft, speed_gnd kt, track_gnd deg, vert_speed ft/min.
CsvTrackFormat trrrj_positions_format();

/// Reads a position file. Throws std::runtime_error naming the file when it cannot be opened
/// or its header lacks a configured column; each bad row is counted with its line number and
/// skipped.
ReadResult read_csv_tracks(const std::filesystem::path& file, const CsvTrackFormat& format);

/// Column names of a per-flight table (one row per flight: identity and route).
struct CsvFlightTableFormat {
  char delimiter = ',';
  std::string flight_id_column = "flight_id";
  std::string callsign_column = "callsign";
  std::string icao_type_column = "aircraft_type";
  std::string origin_column = "adep";        ///< ICAO code of the departure airport
  std::string destination_column = "ades";   ///< ICAO code of the destination airport
};

/// Fills callsign, type and role (FlightRecord: arrival when the destination is
/// `airport_icao`, departure when the origin is) of the tracks listed in the table. Bad rows
/// are counted in `log`; throws std::runtime_error like read_csv_tracks.
void join_csv_flight_table(std::vector<Track>& tracks, const std::filesystem::path& file,
                           const CsvFlightTableFormat& format, const std::string& airport_icao,
                           RejectionLog& log);

} // namespace tma::traffic
