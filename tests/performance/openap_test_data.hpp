#pragma once
/// @file openap_test_data.hpp
/// @brief Where the tests find the shared OpenAP data, and a scratch copy of it to corrupt.
#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

namespace tma::performance::testing {

inline std::string openap_dir() { return std::string(TMA_SHARED_DATA_DIR) + "/openap"; }

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

/// A temporary copy of the parts of the OpenAP folder the loader reads, removed at the end.
class ScratchOpenap {
 public:
  ScratchOpenap() {
    static std::atomic<int> counter{0};
    dir_ = std::filesystem::temp_directory_path() /
           ("tma-perf-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    for (const char* sub : {"aircraft", "dragpolar", "engine", "fuel"}) {
      std::filesystem::copy(std::filesystem::path(openap_dir()) / sub, dir_ / sub,
                            std::filesystem::copy_options::recursive);
    }
  }
  ~ScratchOpenap() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  ScratchOpenap(const ScratchOpenap&) = delete;
  ScratchOpenap& operator=(const ScratchOpenap&) = delete;

  std::string dir() const { return dir_.string(); }
  std::filesystem::path path(const std::string& rel) const { return dir_ / rel; }
  /// Replaces the first occurrence of `from` in a file by `to`; false when absent.
  bool replace(const std::string& rel, const std::string& from, const std::string& to) const {
    std::string text = read_text(path(rel));
    const auto at = text.find(from);
    if (at == std::string::npos) return false;
    text.replace(at, from.size(), to);
    write_text(path(rel), text);
    return true;
  }

 private:
  std::filesystem::path dir_;
};

} // namespace tma::performance::testing
