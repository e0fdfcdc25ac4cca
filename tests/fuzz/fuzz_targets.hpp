#pragma once
/// @file fuzz_targets.hpp
/// @brief The inputs a user or a data set hands the tools, as fuzz targets (issue 20): each
/// takes arbitrary bytes and must end in a result or a clear error (a std::exception), never
/// a crash, a sanitizer report or a hang. scripts/fuzz.sh runs them under libFuzzer (clang,
/// AddressSanitizer and UndefinedBehaviorSanitizer); test_fuzz_corpus runs every committed
/// input through them in the ordinary suite.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace tma::fuzz {

/// Recorded-traffic text: the same bytes as a JSON-records file (EGKK calibration format), a
/// CSV positions file (the TRRRJ format), and through the small parsers they use (numbers,
/// ISO 8601 times, CSV fields, the JSON record scanner, SWIM altitudes).
int traffic_text(const std::uint8_t* data, std::size_t size);

/// One SFO SWIM flight: the bytes up to the first NUL byte as its record file, the rest as
/// its track (alt-swim-path) file, both GeoJSON.
int swim_flight(const std::uint8_t* data, std::size_t size);

/// A solver profile (config/solver/*.yaml).
int solver_yaml(const std::uint8_t* data, std::size_t size);

/// An airport file (config/airports/*.yaml).
int airport_yaml(const std::uint8_t* data, std::size_t size);

/// An AircraftState sample as any DDS participant may send it: the bytes as its serialized
/// payload (CDR with its encapsulation header), decoded by the generated type, converted
/// and checked as the states reader and the traffic picture check every sample (IDL
/// bounds, value ranges, plausibility). Built with the DDS adapters only (TMA_DDS).
int state_sample(const std::uint8_t* data, std::size_t size);

struct Target {
  const char* name;  ///< also the corpus folder, tests/fuzz/corpus/<name>
  int (*run)(const std::uint8_t*, std::size_t);
};

/// Every target, by name.
const std::vector<Target>& targets();

/// Removes the files the targets wrote (a folder of this process's own under the system's
/// temporary folder).
void remove_scratch_files();

}  // namespace tma::fuzz
