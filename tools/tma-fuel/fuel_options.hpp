#pragma once
/// @file fuel_options.hpp
/// @brief Command line of tma-fuel.
#include <filesystem>
#include <optional>
#include <string>

#include "adapters/traffic/passage_window.hpp"
#include "dataset_cli.hpp"

namespace tma::tools {

struct FuelOptions {
  DatasetOptions data;
  traffic::WindowSelect select = traffic::WindowSelect::Active;
  std::string openap_dir;          ///< "" = the built-in A320 for every type
  double interval_s = 0;           ///< 0: the recorded sampling; else resampled (20, 10 s)
  double smoothing_half_window_s = -1;  ///< estimate 3's; < 0: two sample intervals
  std::filesystem::path csv_out;   ///< "" = no CSV
};

/// Parses argv. Returns nothing after printing help or a usage error (`exit_code` set to
/// what main should return).
std::optional<FuelOptions> parse_fuel_options(int argc, char** argv, int& exit_code);

} // namespace tma::tools
