#pragma once
/// @file csv_table.hpp
/// @brief Row-by-row access to a CSV file with a header line, by column name.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "file_text.hpp"

namespace tma::traffic {

class RejectionLog;

class CsvTable {
 public:
  /// Reads the file and its header. Throws std::runtime_error naming the file when it cannot
  /// be opened or has no header line.
  CsvTable(const std::filesystem::path& file, char delimiter);

  /// Index of `name` in the header; nothing for an empty name (column not configured).
  /// Throws std::runtime_error naming the file, the column and the header's columns when a
  /// configured name is absent.
  std::optional<std::size_t> column(const std::string& name) const;

  /// Advances to the next non-blank data row. A row that does not split (unterminated quote)
  /// or has a column count unlike the header's is counted in `log` and skipped.
  bool next(RejectionLog& log);

  const std::vector<std::string>& fields() const { return fields_; }
  const std::string& field(std::size_t column) const { return fields_[column]; }
  std::size_t line() const { return line_; }              ///< 1-based line of the row
  std::size_t rows_seen() const { return rows_seen_; }    ///< data rows, good or bad
  std::string where() const;                              ///< "file:line"
  const std::string& damage() const { return file_.damage; }

 private:
  std::string path_;
  char delimiter_;
  FileText file_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
  std::size_t rows_seen_ = 0;
  std::vector<std::string> header_;
  std::vector<std::string> fields_;
};

} // namespace tma::traffic
