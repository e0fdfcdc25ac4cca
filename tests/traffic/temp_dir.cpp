#include "temp_dir.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>

namespace tma::traffic::test {

TempDir::TempDir(const std::string& tag)
    : path_(std::filesystem::temp_directory_path() / ("tma-traffic-" + tag + "-" + std::to_string(getpid()))) {
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;  // never throw from a destructor; a leftover temp folder is harmless
  std::filesystem::remove_all(path_, ec);
}

std::filesystem::path TempDir::write(const std::string& name, const std::string& text) const {
  const std::filesystem::path p = path_ / name;
  std::filesystem::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + p.string());
  return p;
}

} // namespace tma::traffic::test
