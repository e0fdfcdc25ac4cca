#pragma once
/// @file tracks_options.hpp
/// @brief Command line of tma-tracks.
#include <filesystem>
#include <optional>
#include <string>

#include "adapters/traffic/cleaning_settings.hpp"
#include "adapters/traffic/dataset.hpp"

namespace tma::tools {

/// Which passages the window selects.
enum class WindowSelect {
  Entered,  ///< entry time in [from, to): the flights that entered the TMA in the window
  Active,   ///< in the TMA at some time in [from, to): what a replay of the window contains
};

struct TracksOptions {
  traffic::DatasetSpec dataset;
  std::filesystem::path runways_csv;
  std::string arrival_runway;
  std::string departure_runway;
  double tma_radius_m = 30000;
  std::optional<double> from_s;  ///< UTC epoch s; nothing = open
  std::optional<double> to_s;
  WindowSelect select = WindowSelect::Entered;
  traffic::CleaningSettings cleaning;
  std::filesystem::path csv_out;  ///< "" = no CSV
  bool quiet = false;             ///< summary only, no per-flight lines
};

/// Parses argv. Returns nothing after printing help or a usage error (`exit_code` set to
/// what main should return).
std::optional<TracksOptions> parse_tracks_options(int argc, char** argv, int& exit_code);

} // namespace tma::tools
