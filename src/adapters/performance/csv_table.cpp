#include "csv_table.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "performance_data_error.hpp"

namespace tma::performance {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

/// Splits the whole text into records of cells; a quoted cell may hold commas and newlines.
/// `record_lines` gets the 1-based line where each record starts.
std::vector<std::vector<std::string>> split_records(const std::string& text,
                                                    std::vector<int>& record_lines) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string cell;
  bool quoted = false;
  bool any = false;  // the current record has content
  int line = 1;
  int record_line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          cell += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        cell += c;
      }
      continue;
    }
    if (c == '"') {
      quoted = true;
      any = true;
    } else if (c == ',') {
      record.push_back(trim(cell));
      cell.clear();
      any = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      if (any || !trim(cell).empty()) {
        record.push_back(trim(cell));
        records.push_back(std::move(record));
        record_lines.push_back(record_line);
      }
      record.clear();
      cell.clear();
      any = false;
      ++line;
      record_line = line;
    } else {
      cell += c;
    }
  }
  if (any || !trim(cell).empty()) {
    record.push_back(trim(cell));
    records.push_back(std::move(record));
    record_lines.push_back(record_line);
  }
  return records;
}

} // namespace

CsvTable CsvTable::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw PerformanceDataError(path, "", "cannot open the file");
  std::ostringstream buf;
  buf << in.rdbuf();
  std::string text = buf.str();
  if (text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);  // BOM

  CsvTable t;
  t.file_ = path;
  std::vector<int> lines;
  auto records = split_records(text, lines);
  if (records.empty()) throw PerformanceDataError(path, "", "the file is empty (a header row is needed)");
  t.header_ = std::move(records.front());
  for (std::size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() < t.header_.size()) {
      throw PerformanceDataError(path, "line " + std::to_string(lines[r]),
                                 "has " + std::to_string(records[r].size()) + " cells, the header has " +
                                     std::to_string(t.header_.size()));
    }
    t.cells_.push_back(std::move(records[r]));
    t.lines_.push_back(lines[r]);
  }
  return t;
}

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == name) return i;
  }
  std::string have;
  for (const auto& h : header_) have += (have.empty() ? "" : ", ") + h;
  throw PerformanceDataError(file_, name, "missing column (the header has: " + have + ")");
}

double CsvTable::number(std::size_t row, std::size_t col) const {
  const std::string& s = cells_[row][col];
  const std::string field = "line " + std::to_string(lines_[row]) + ", column " + header_[col];
  if (s.empty()) throw PerformanceDataError(file_, field, "is blank, a number is needed");
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || !std::isfinite(v)) {
    throw PerformanceDataError(file_, field, "'" + s + "' is not a finite number");
  }
  return v;
}

} // namespace tma::performance
