#pragma once
/// @file measured_flight.hpp
/// @brief Readers of recorded flights with measured fuel flow (data README
/// `fuel-validation/`): the A320 QAR CSV and the A320 flight-data-recorder JSON. They give
/// what an ADS-B track lacks (true airspeed, heading, mass, fuel flow), so the fuel
/// estimates can be checked against a measured burn.
#include <filesystem>
#include <string>
#include <vector>

#include "rejection_log.hpp"
#include "track.hpp"

namespace tma::traffic {

/// One record, SI; values a source does not give are kUnknown.
struct MeasuredRecord {
  double time_s = 0;                    ///< seconds from the file's own epoch
  double pressure_altitude_m = kUnknown;  ///< standard-pressure altitude (the ISA height)
  double tas_mps = kUnknown;
  double vertical_rate_mps = kUnknown;  ///< positive up
  double ground_speed_mps = kUnknown;
  double track_chi_rad = kUnknown;      ///< course over ground, CCW from east (SPEC C2)
  double heading_chi_rad = kUnknown;    ///< air heading, CCW from east
  double mass_kg = kUnknown;
  double fuel_flow_kgps = kUnknown;     ///< all engines together
};

struct MeasuredFlight {
  std::string source;  ///< file, for messages
  std::vector<MeasuredRecord> records;  ///< in time order
  RejectionLog rejections;  ///< rows dropped, counted per reason
};

/// `flight_a320_qar.csv` (1 Hz): FLIGHT_TIME s, ALTI_STD_FT, TRUE_AIR_SPD_KT, VERT_SPD_FTMN,
/// GRND_SPD_KT, MASS_KG and FUEL_FLOW_KGH, which is per engine (the cruise mass loss matches
/// engine_count times the column). No track or heading. Throws std::runtime_error naming the
/// file when it cannot be read or lacks a column; a row with a bad number is counted and
/// skipped.
MeasuredFlight read_qar_csv(const std::filesystem::path& file, int engine_count = 2);

/// `fuelflow_a320.json.gz` (1 Hz; gzip or plain): column objects keyed by row number:
/// timestamp ms, altitude ft (standard pressure), groundspeed kt, track deg (true), CAS kt,
/// drift deg (track minus heading), weight kg and fuelflow kg/h (total). TAS comes from CAS
/// at the ISA of the pressure altitude; heading = track - drift. Throws std::runtime_error
/// naming the file when it cannot be parsed or lacks a column.
MeasuredFlight read_fdr_json(const std::filesystem::path& file);

} // namespace tma::traffic
