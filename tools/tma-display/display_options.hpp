#pragma once
/// @file display_options.hpp
/// @brief tma-display's command line: where to listen, and one of two sources (a finished
/// run played back, or the service's live DDS topics).
#include <optional>
#include <string>

#include "adapters/display/display_server.hpp"

namespace tma::display {

struct DisplayOptions {
  ServerSettings server;
  // Playback (--play RUN_DIR).
  std::string play_dir;
  std::string scenario;  ///< the run's scenario (geometry); empty: <run>/scenario.yaml if any
  std::string solver;    ///< empty: the scenario's profile
  /// Playback: this many times real time (default 1); live: the service's clock rate K
  /// (default: its file's), which sets how long "two intervals" is on the page.
  std::optional<double> rate;
  bool loop = false;     ///< playback: start again after the last step
  bool wait_for_browser = false;  ///< playback: start when the first browser connects
  // Live (no --play).
  std::string service_file;  ///< the service's YAML: airport, solver, topics, QoS, domain
  std::optional<int> domain;  ///< overrides the service file's
  /// DDS-Security material (scripts/dds-security.sh); empty: the service file's dds.security
  /// (its dir when enabled). Either way the display takes the "display" role.
  std::string security_dir;

  bool playback() const { return !play_dir.empty(); }
};

/// Parses argv; prints help or the error and returns the exit code to leave with, or
/// nothing to go on.
std::optional<int> parse_display_options(int argc, char** argv, DisplayOptions& o);

} // namespace tma::display
