#pragma once
/// @file replay_options.hpp
/// @brief Command line of tma-replay.
#include <optional>
#include <string>

#include "adapters/replay/replay_settings.hpp"
#include "dataset_cli.hpp"

namespace tma::tools {

struct ReplayOptions {
  DatasetOptions data;
  replay::ReplaySettings replay;
  double rate = 1.0;                 ///< K: K times faster than real time
  int domain = 0;
  std::string qos_file;
  std::string network = "host";      ///< loopback | host: the participant profile
  std::string security_dir;          ///< DDS-Security material, role "source"; empty: off
  std::string states_topic = "tma/aircraft_states";
  std::string openap_dir;            ///< mass estimates; empty: the built-in A320
  double wait_subscriber_s = 30.0;   ///< at start: how long to wait for a state reader; 0 = do not wait
  bool quiet = false;                ///< no progress bar
};

/// Parses argv. Returns nothing after printing help or a usage error (`exit_code` set to
/// what main should return).
std::optional<ReplayOptions> parse_replay_options(int argc, char** argv, int& exit_code);

} // namespace tma::tools
