#pragma once
/// @file temp_dir.hpp
/// @brief A scratch folder for one test, removed afterwards.
#include <filesystem>
#include <string>

namespace tma::traffic::test {

class TempDir {
 public:
  /// A fresh folder under the system temp folder, named after `tag` and the process id so
  /// that parallel ctest processes do not share it.
  explicit TempDir(const std::string& tag);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// Writes `text` to `name` inside the folder and returns its path.
  std::filesystem::path write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

} // namespace tma::traffic::test
