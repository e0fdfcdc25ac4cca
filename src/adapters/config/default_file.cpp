#include "default_file.hpp"

#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace tma::config {

namespace fs = std::filesystem;

std::vector<std::string> default_file_folders(const std::string& working_dir, const std::string& executable_dir) {
  std::vector<std::string> folders;
  if (!working_dir.empty()) folders.push_back(fs::path(working_dir).lexically_normal().string());
  if (!executable_dir.empty()) {
    for (fs::path p = fs::path(executable_dir).lexically_normal();; p = p.parent_path()) {
      folders.push_back(p.string());
      if (p == p.parent_path() || p.parent_path().empty()) break;
    }
  }
  return folders;
}

std::string find_default_file(const std::string& relative, const std::string& option, const std::string& working_dir,
                              const std::string& executable_dir) {
  const std::vector<std::string> folders = default_file_folders(working_dir, executable_dir);
  std::string searched;
  for (const std::string& folder : folders) {
    const fs::path candidate = fs::path(folder) / relative;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) return candidate.lexically_normal().string();
    searched += (searched.empty() ? "" : ", ") + folder;
  }
  throw std::runtime_error("no " + option + " given and the default " + relative +
                           " was not found in the working folder or above the executable (searched: " +
                           (searched.empty() ? std::string("nothing") : searched) + "): name the file with " + option);
}

std::string find_default_file(const std::string& relative, const std::string& option) {
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  return find_default_file(relative, option, ec ? std::string() : cwd.string(), executable_dir());
}

std::string executable_dir() {
  std::error_code ec;
  // Linux only, as the whole project: the kernel's link to the running image, so a tool
  // started from PATH or through a symlink still finds the tree it was built in.
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

}  // namespace tma::config
