#include "fuel_options.hpp"

#include <CLI/CLI.hpp>

namespace tma::tools {

std::optional<FuelOptions> parse_fuel_options(int argc, char** argv, int& exit_code) {
  FuelOptions o;
  CLI::App app{"tma-fuel: fuel estimates 1 and 2 (the report's) and 3 (whole-track) of every flight's TMA "
               "passage in a recorded data set"};
  DatasetCli data(app, o.data, 30.0);
  std::string select = "active";
  app.add_option("--select", select, "entered: entry in the window; active: in the TMA during the window")
      ->check(CLI::IsMember({"entered", "active"}))
      ->capture_default_str();
  app.add_option("--openap", o.openap_dir, "OpenAP data folder (types other than the A320)");
  app.add_option("--interval", o.interval_s, "resample the passages to this interval, s (0: as recorded)")
      ->check(CLI::Range(0.0, 600.0))
      ->capture_default_str();
  app.add_option("--smoothing", o.smoothing_half_window_s,
                 "estimate 3's smoothing half-window, s (default two sample intervals; 0: none)");
  app.add_option("--csv", o.csv_out, "write the per-flight table to this CSV file");
  if (!data.parse(app, argc, argv, "tma-fuel", exit_code)) return std::nullopt;
  o.select = select == "active" ? traffic::WindowSelect::Active : traffic::WindowSelect::Entered;
  return o;
}

} // namespace tma::tools
