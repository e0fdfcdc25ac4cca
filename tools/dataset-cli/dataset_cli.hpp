#pragma once
/// @file dataset_cli.hpp
/// @brief The options of a recorded data set on a tool's command line (tma-tracks,
/// tma-replay): the data set and its format, the airport and its runways in use, the TMA
/// radius, the time window and the cleaning's nominal wind.
#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

#include "adapters/traffic/cleaning_settings.hpp"
#include "adapters/traffic/dataset.hpp"
#include "adapters/traffic/ourairports.hpp"
#include "adapters/traffic/passage_window.hpp"

namespace tma::tools {

struct DatasetOptions {
  traffic::DatasetSpec dataset;
  std::filesystem::path runways_csv = "../shared/data/airports/ourairports-runways.csv";
  traffic::AirportOptions airport;  ///< runways in use and the TMA radius
  traffic::TimeWindow window;
  traffic::CleaningSettings cleaning;
};

/// Adds the options to an app; finish() converts the ones given as text after parsing.
class DatasetCli {
 public:
  DatasetCli(CLI::App& app, DatasetOptions& options, double default_radius_km);
  /// After CLI::App::parse. Returns an error naming the option and what it allows, or "".
  std::string finish();
  /// Parses argv into `app` and finishes. False after printing help or a usage error
  /// (prefixed with `tool`), with `exit_code` set to what main should return.
  bool parse(CLI::App& app, int argc, char** argv, const char* tool, int& exit_code);

 private:
  DatasetOptions& o_;
  std::string format_ = "sfo-swim", from_, to_;
  double radius_km_;
  bool no_source_track_ = false;
  std::string csv_columns_, csv_alt_ = "ft", csv_speed_ = "kt", csv_vrate_ = "ftmin", csv_time_ = "iso";
};

} // namespace tma::tools
