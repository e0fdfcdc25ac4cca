#include "fuzz_targets.hpp"

#include <unistd.h>

#include <exception>
#include <filesystem>
#include <fstream>
#include <string_view>

#include "adapters/config/airport_config.hpp"
#include "adapters/config/solver_config.hpp"
#include "adapters/traffic/csv_line.hpp"
#include "adapters/traffic/csv_track_reader.hpp"
#include "adapters/traffic/json_record_scanner.hpp"
#include "adapters/traffic/json_records_reader.hpp"
#include "adapters/traffic/number_text.hpp"
#include "adapters/traffic/sfo_swim_reader.hpp"
#include "adapters/traffic/swim_altitude.hpp"
#include "adapters/traffic/utc_time.hpp"

#ifdef TMA_FUZZ_DDS
#include <cstring>

#include "adapters/dds/decode_or_drop.hpp"
#include "adapters/dds/state_conversion.hpp"
#include "service/plausibility.hpp"
#include "service/sample_validation.hpp"
#include "tma_idl/aircraft_statePubSubTypes.h"
#endif

namespace tma::fuzz {
namespace {

namespace fs = std::filesystem;

/// A folder of this process's own (the readers take paths), emptied for each input.
fs::path scratch_dir() {
  static const fs::path dir = fs::temp_directory_path() / ("tma-fuzz-" + std::to_string(::getpid()));
  return dir;
}

fs::path write_file(const std::string& name, std::string_view bytes) {
  const fs::path path = scratch_dir() / name;
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

std::string_view text_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Runs `read`; an exception derived from std::exception is a clear error, which is fine.
template <typename Read>
int expect_result_or_error(Read read) {
  try {
    read();
  } catch (const std::exception&) {
  }
  return 0;
}

}  // namespace

int traffic_text(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = text_of(data, size);
  (void)traffic::scan_json_records(text);
  (void)traffic::parse_number(text);
  (void)traffic::trim_blanks(text);
  (void)traffic::parse_iso8601_utc(text);
  (void)traffic::parse_swim_altitude(text);
  std::vector<std::string> fields;
  (void)traffic::split_csv_line(text, ',', fields);
  fs::remove_all(scratch_dir());
  const fs::path json = write_file("records.json", text);
  expect_result_or_error([&] { (void)traffic::read_json_records(json, traffic::egkk_calibration_format()); });
  const fs::path csv = write_file("positions.csv", text);
  expect_result_or_error([&] { (void)traffic::read_csv_tracks(csv, traffic::trrrj_positions_format()); });
  return 0;
}

int swim_flight(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = text_of(data, size);
  const std::size_t split = text.find('\0');
  fs::remove_all(scratch_dir());
  const fs::path record = write_file("1/1.geojson", text.substr(0, split));
  if (split != std::string_view::npos) write_file("1/1-alt-swim-path.geojson", text.substr(split + 1));
  expect_result_or_error([&] {
    traffic::ReadResult result;
    traffic::read_sfo_swim_flight(record, traffic::SfoSwimOptions{}, result);
  });
  return 0;
}

int solver_yaml(const std::uint8_t* data, std::size_t size) {
  fs::remove_all(scratch_dir());
  const fs::path file = write_file("solver.yaml", text_of(data, size));
  expect_result_or_error([&] { (void)config::load_solver_config(file.string()); });
  return 0;
}

int airport_yaml(const std::uint8_t* data, std::size_t size) {
  fs::remove_all(scratch_dir());
  const fs::path file = write_file("airport.yaml", text_of(data, size));
  expect_result_or_error([&] { (void)config::load_airport_config(file.string()); });
  return 0;
}

#ifdef TMA_FUZZ_DDS
int state_sample(const std::uint8_t* data, std::size_t size) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  dds::DecodeOrDrop<tma_idl::AircraftStatePubSubType> type;  // as the states reader decodes it
  tma_idl::AircraftState sample;
  if (!type.deserialize(&payload, &sample)) return 0;  // not a sample: Fast DDS drops it
  const dds::StateMessage m = dds::from_idl(sample);
  (void)dds::check_bounds(m);
  (void)service::check_sample_values(m, service::SampleLimits{});
  (void)service::check_plausibility(m, 0.78, service::PlausibilityLimits{});
  return 0;
}
#endif

void remove_scratch_files() { fs::remove_all(scratch_dir()); }

const std::vector<Target>& targets() {
  static const std::vector<Target> all = {{"traffic_text", traffic_text},
                                          {"swim_flight", swim_flight},
                                          {"solver_yaml", solver_yaml},
                                          {"airport_yaml", airport_yaml},
#ifdef TMA_FUZZ_DDS
                                          {"state_sample", state_sample},
#endif
  };
  return all;
}

}  // namespace tma::fuzz
