#pragma once
/// @file json_record_scanner.hpp
/// @brief Finds the top-level objects of a JSON array of records, or of JSON Lines, without
/// parsing the whole document, so that one bad or cut record does not lose the others.
#include <cstddef>
#include <string_view>
#include <vector>

namespace tma::traffic {

struct JsonRecordSpan {
  std::size_t begin = 0;  ///< offset of '{'
  std::size_t end = 0;    ///< one past the matching '}' (or the text's end when cut)
  bool complete = false;  ///< false when the text ends inside the record
};

struct JsonRecordScan {
  std::vector<JsonRecordSpan> records;
  /// Offsets of text between records that is neither blank, ',', nor the array's brackets.
  std::vector<std::size_t> stray_offsets;
};

/// Brace matching that respects strings and escapes; it does not validate the records
/// themselves (each is parsed on its own afterwards).
JsonRecordScan scan_json_records(std::string_view text);

} // namespace tma::traffic
