#pragma once
/// @file config_error.hpp
/// @brief The error every config problem raises: it names the file, the key and what was
/// allowed (STYLE 6).
#include <stdexcept>
#include <string>

namespace tma::config {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, const std::string& key, const std::string& what)
      : std::runtime_error(file + ": " + (key.empty() ? std::string() : "key '" + key + "': ") + what),
        file_(file), key_(key) {}
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  std::string key_;
};

} // namespace tma::config
