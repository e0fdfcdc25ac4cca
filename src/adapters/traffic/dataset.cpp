#include "dataset.hpp"

namespace tma::traffic {

std::optional<DatasetFormat> parse_dataset_format(std::string_view name) {
  if (name == "sfo-swim") return DatasetFormat::SfoSwim;
  if (name == "csv") return DatasetFormat::Csv;
  if (name == "json-records") return DatasetFormat::JsonRecords;
  return std::nullopt;
}

const char* to_string(DatasetFormat format) {
  switch (format) {
    case DatasetFormat::Csv: return "csv";
    case DatasetFormat::JsonRecords: return "json-records";
    case DatasetFormat::SfoSwim: break;
  }
  return "sfo-swim";
}

ReadResult read_dataset(const DatasetSpec& spec) {
  switch (spec.format) {
    case DatasetFormat::Csv: {
      ReadResult r = read_csv_tracks(spec.path, spec.csv);
      if (!spec.flight_table.empty()) {
        join_csv_flight_table(r.tracks, spec.flight_table, spec.csv_flights, spec.airport_icao, r.rejections);
      }
      return r;
    }
    case DatasetFormat::JsonRecords: return read_json_records(spec.path, spec.json);
    case DatasetFormat::SfoSwim: break;
  }
  return read_sfo_swim(spec.path, spec.sfo);
}

} // namespace tma::traffic
