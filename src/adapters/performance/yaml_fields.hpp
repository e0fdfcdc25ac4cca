#pragma once
/// @file yaml_fields.hpp
/// @brief Required fields of an OpenAP YAML file, by dotted key path ("wing.area"), with
/// errors that name the file, the key and the allowed range. OpenAP files carry many keys
/// this project does not use, so unknown keys are ignored here (unlike the strict config
/// reader).
#include <limits>
#include <string>

#include <yaml-cpp/yaml.h>

namespace tma::performance {

class YamlFields {
 public:
  /// Parses a file; throws PerformanceDataError (with the line) when it is missing or not YAML,
  /// or when its top level is not a mapping.
  static YamlFields load(const std::string& path);

  const std::string& file() const { return file_; }
  /// True when the key path exists and is not null.
  bool has(const std::string& key_path) const;
  /// A required number in [min, max].
  double number(const std::string& key_path, double min,
                double max = std::numeric_limits<double>::max()) const;
  /// A required integer in [min, max].
  int integer(const std::string& key_path, int min, int max) const;
  /// A required non-empty string.
  std::string text(const std::string& key_path) const;

 private:
  YAML::Node find(const std::string& key_path) const;  // null node when absent
  YAML::Node scalar(const std::string& key_path) const;  // throws when absent or not a scalar

  YAML::Node root_;
  std::string file_;
};

} // namespace tma::performance
