#pragma once
/// @file default_file.hpp
/// @brief Where a tool finds a file of the project's `config/` tree that no option named
/// (tma-plant's and tma-replay's QoS file, tma-display's service file, tma-bench's scenario
/// and solver). A default baked in at build time as an absolute path of the source tree
/// breaks as soon as that tree moves or the binaries are copied elsewhere (issue 17), so
/// defaults are relative paths, resolved at run time as tma-advisord resolves the paths in
/// its service file: against a known folder, never against where the build happened.
#include <string>
#include <vector>

namespace tma::config {

/// The folders searched, in order, for a relative default: the working folder, then the
/// executable's folder and each folder above it (a build tree inside the source tree,
/// `build/tools/tma-plant/tma-plant`, finds the source tree's `config/`).
std::vector<std::string> default_file_folders(const std::string& working_dir, const std::string& executable_dir);

/// The first `folder/relative` that exists among default_file_folders(working_dir,
/// executable_dir). Throws std::runtime_error naming `relative`, every folder searched and
/// `option`, the command-line option that names the file instead.
std::string find_default_file(const std::string& relative, const std::string& option, const std::string& working_dir,
                              const std::string& executable_dir);

/// The same from this process's working folder and executable (/proc/self/exe).
std::string find_default_file(const std::string& relative, const std::string& option);

/// The folder of this process's executable; empty when the system does not say.
std::string executable_dir();

}  // namespace tma::config
