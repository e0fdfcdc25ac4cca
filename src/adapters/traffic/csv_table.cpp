#include "csv_table.hpp"

#include <algorithm>
#include <stdexcept>
#include <string_view>

#include "csv_line.hpp"
#include "number_text.hpp"
#include "rejection_log.hpp"

namespace tma::traffic {

CsvTable::CsvTable(const std::filesystem::path& file, char delimiter)
    : path_(file.string()), delimiter_(delimiter), file_(read_file_text(file)) {
  // The header is the first non-blank line; it must split like any row.
  while (pos_ < file_.text.size()) {
    const std::size_t end = std::min(file_.text.find('\n', pos_), file_.text.size());
    const std::string_view line(file_.text.data() + pos_, end - pos_);
    pos_ = end + 1;
    ++line_;
    if (trim_blanks(line).empty()) continue;
    if (!split_csv_line(line, delimiter_, header_)) {
      throw std::runtime_error(where() + ": header has an unterminated quote");
    }
    for (std::string& h : header_) h = std::string(trim_blanks(h));
    return;
  }
  throw std::runtime_error(path_ + ": no header line");
}

std::optional<std::size_t> CsvTable::column(const std::string& name) const {
  if (name.empty()) return std::nullopt;
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == name) return i;
  }
  std::string known;
  for (const std::string& h : header_) known += (known.empty() ? "" : ", ") + h;
  throw std::runtime_error(path_ + ": no column '" + name + "' in the header (columns: " + known + ")");
}

bool CsvTable::next(RejectionLog& log) {
  while (pos_ < file_.text.size()) {
    const std::size_t end = std::min(file_.text.find('\n', pos_), file_.text.size());
    const std::string_view text(file_.text.data() + pos_, end - pos_);
    pos_ = end + 1;
    ++line_;
    if (trim_blanks(text).empty()) continue;
    ++rows_seen_;
    if (!split_csv_line(text, delimiter_, fields_)) {
      log.add(Reject::MalformedRecord, where() + ": unterminated quote");
      continue;
    }
    if (fields_.size() != header_.size()) {
      log.add(Reject::MalformedRecord, where() + ": " + std::to_string(fields_.size()) + " columns, the header has " +
                                           std::to_string(header_.size()));
      continue;
    }
    return true;
  }
  return false;
}

std::string CsvTable::where() const { return path_ + ":" + std::to_string(line_); }

} // namespace tma::traffic
