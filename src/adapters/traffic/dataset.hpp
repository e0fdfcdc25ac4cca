#pragma once
/// @file dataset.hpp
/// @brief One entry point to the readers, for tools: a data set is a format and a path.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "csv_track_reader.hpp"
#include "json_records_reader.hpp"
#include "read_result.hpp"
#include "sfo_swim_reader.hpp"

namespace tma::traffic {

enum class DatasetFormat { SfoSwim, Csv, JsonRecords };

/// "sfo-swim", "csv", "json-records"; nothing otherwise.
std::optional<DatasetFormat> parse_dataset_format(std::string_view name);
const char* to_string(DatasetFormat format);

struct DatasetSpec {
  DatasetFormat format = DatasetFormat::SfoSwim;
  std::filesystem::path path;            ///< the SWIM folder, or the CSV / JSON records file
  std::filesystem::path flight_table;    ///< CSV only, optional: per-flight table to join
  std::string airport_icao;              ///< to give roles from a flight table's route
  SfoSwimOptions sfo;
  CsvTrackFormat csv = trrrj_positions_format();
  CsvFlightTableFormat csv_flights;
  JsonRecordFormat json;
};

/// Reads the data set with the reader of its format. Throws std::runtime_error naming the
/// path for a missing file or folder or a misconfigured column.
ReadResult read_dataset(const DatasetSpec& spec);

} // namespace tma::traffic
