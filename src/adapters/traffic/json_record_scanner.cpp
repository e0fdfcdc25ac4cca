#include "json_record_scanner.hpp"

namespace tma::traffic {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

} // namespace

JsonRecordScan scan_json_records(std::string_view text) {
  JsonRecordScan scan;
  std::size_t i = 0;
  while (i < text.size() && is_blank(text[i])) ++i;
  // Between records we are at "base" depth: 1 inside a top-level array, 0 for JSON Lines.
  const bool in_array = i < text.size() && text[i] == '[';
  if (in_array) ++i;
  bool stray_run = false;
  while (i < text.size()) {
    const char c = text[i];
    if (c != '{') {
      const bool separator = is_blank(c) || c == ',' || (in_array && c == ']');
      if (!separator && !stray_run) scan.stray_offsets.push_back(i);
      stray_run = !separator;
      ++i;
      continue;
    }
    stray_run = false;
    JsonRecordSpan rec;
    rec.begin = i;
    int depth = 0;
    bool in_string = false, escaped = false;
    for (; i < text.size(); ++i) {
      const char d = text[i];
      if (in_string) {
        if (escaped) escaped = false;
        else if (d == '\\') escaped = true;
        else if (d == '"') in_string = false;
        continue;
      }
      if (d == '"') in_string = true;
      else if (d == '{' || d == '[') ++depth;
      else if ((d == '}' || d == ']') && --depth == 0) {
        rec.complete = true;
        ++i;
        break;
      }
    }
    rec.end = i;
    scan.records.push_back(rec);
  }
  return scan;
}

} // namespace tma::traffic
