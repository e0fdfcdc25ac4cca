#include "tracks_options.hpp"

#include <CLI/CLI.hpp>

namespace tma::tools {

std::optional<TracksOptions> parse_tracks_options(int argc, char** argv, int& exit_code) {
  TracksOptions o;
  CLI::App app{"tma-tracks: the flights of a recorded data set that enter the TMA, with their role, type and "
               "entry/exit times (UTC)"};
  DatasetCli data(app, o.data, 30.0);
  std::string select = "entered";
  app.add_option("--select", select, "entered: entry in the window; active: in the TMA during the window")
      ->check(CLI::IsMember({"entered", "active"}))
      ->capture_default_str();
  app.add_option("--csv", o.csv_out, "write the selected flights to this CSV file");
  app.add_flag("--quiet", o.quiet, "print the summary only");
  if (!data.parse(app, argc, argv, "tma-tracks", exit_code)) return std::nullopt;
  o.select = select == "active" ? traffic::WindowSelect::Active : traffic::WindowSelect::Entered;
  return o;
}

} // namespace tma::tools
