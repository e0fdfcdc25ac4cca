#pragma once
/// @file csv_table.hpp
/// @brief A small RFC 4180 reader for OpenAP's CSV tables: a header row, quoted fields
/// (engines.csv has names like "CF6-50C1, -C2"), CRLF or LF line ends. Values stay text;
/// the caller parses only the rows it uses, so a blank cell in an unused row is no error.
#include <string>
#include <vector>

namespace tma::performance {

class CsvTable {
 public:
  /// Reads a whole file; throws PerformanceDataError when it is missing, empty, or a row
  /// has fewer cells than the header.
  static CsvTable load(const std::string& path);

  const std::string& file() const { return file_; }
  std::size_t rows() const { return cells_.size(); }
  /// Index of a header column; throws PerformanceDataError naming the file and column.
  std::size_t column(const std::string& name) const;
  /// Raw text of a cell (trimmed).
  const std::string& text(std::size_t row, std::size_t col) const { return cells_[row][col]; }
  /// 1-based line of a row in the file (for messages).
  int line(std::size_t row) const { return lines_[row]; }
  /// A cell as a number; throws PerformanceDataError naming file, line and column when it is
  /// blank or not a finite number.
  double number(std::size_t row, std::size_t col) const;
  /// True when the cell is blank.
  bool blank(std::size_t row, std::size_t col) const { return cells_[row][col].empty(); }

 private:
  std::string file_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> cells_;
  std::vector<int> lines_;
};

} // namespace tma::performance
