#pragma once
/// @file performance_data_error.hpp
/// @brief The error every performance-data problem raises: it names the file, the field
/// (key path or CSV column, with the line where known) and what is wrong (CONTRIBUTING
/// "Errors").
#include <stdexcept>
#include <string>

namespace tma::performance {

class PerformanceDataError : public std::runtime_error {
 public:
  PerformanceDataError(const std::string& file, const std::string& field, const std::string& what)
      : std::runtime_error(file + ": " + (field.empty() ? std::string() : "field '" + field + "': ") +
                           what),
        file_(file),
        field_(field) {}
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  std::string file_;
  std::string field_;
};

} // namespace tma::performance
