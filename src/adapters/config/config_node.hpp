#pragma once
/// @file config_node.hpp
/// @brief Strict reading of a YAML mapping: every key read is recorded, `finish()` rejects
/// any key that was not, and numeric reads check a range. Unlike a loader that keeps
/// defaults on a typo, a misspelt key is an error naming the file, the key and the keys
/// allowed there.
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "config_error.hpp"

namespace tma::config {

class ConfigNode {
 public:
  /// Loads a whole file; throws ConfigError when it is missing or not YAML.
  static ConfigNode load_file(const std::string& path);

  ConfigNode(YAML::Node node, std::string file, std::string path);

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  bool has(const std::string& key) const;

  /// A number in [min, max]; `fallback` when absent.
  double number(const std::string& key, double fallback, double min, double max);
  /// A required number in [min, max].
  double required_number(const std::string& key, double min, double max);
  /// An integer in [min, max]; `fallback` when absent.
  long long integer(const std::string& key, long long fallback, long long min, long long max);
  bool boolean(const std::string& key, bool fallback);
  /// A string; when `allowed` is not empty it must be one of them.
  std::string text(const std::string& key, const std::string& fallback,
                    const std::vector<std::string>& allowed = {});
  std::string required_text(const std::string& key, const std::vector<std::string>& allowed = {});

  /// A nested mapping (an empty one when absent).
  ConfigNode child(const std::string& key);
  /// A sequence of mappings (empty when absent).
  std::vector<ConfigNode> sequence(const std::string& key);
  /// A sequence of numbers, each in [min, max].
  std::vector<double> numbers(const std::string& key, double min, double max);

  /// Throws on any key of this mapping that was never read.
  void finish() const;

  /// Full dotted name of a key below this node.
  std::string key_path(const std::string& key) const;

 private:
  YAML::Node scalar_node(const std::string& key);
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> read_;
};

} // namespace tma::config
