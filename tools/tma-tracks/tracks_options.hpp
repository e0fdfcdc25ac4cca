#pragma once
/// @file tracks_options.hpp
/// @brief Command line of tma-tracks.
#include <filesystem>
#include <optional>

#include "adapters/traffic/passage_window.hpp"
#include "dataset_cli.hpp"

namespace tma::tools {

struct TracksOptions {
  DatasetOptions data;
  traffic::WindowSelect select = traffic::WindowSelect::Entered;
  std::filesystem::path csv_out;  ///< "" = no CSV
  bool quiet = false;             ///< summary only, no per-flight lines
};

/// Parses argv. Returns nothing after printing help or a usage error (`exit_code` set to
/// what main should return).
std::optional<TracksOptions> parse_tracks_options(int argc, char** argv, int& exit_code);

} // namespace tma::tools
