/// tma-refly: re-flies a recorded UTC window of a data set in closed loop (the optimiser and
/// the plant, tma-sim's run) from the flights' recorded TMA entries, and sets each simulated
/// flight's fuel F_s against the recorded estimates F_1 and F_2 (issue 16 part 3).
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <iostream>

#include "adapters/traffic/utc_time.hpp"
#include "refly_cli.hpp"
#include "refly_run.hpp"

int main(int argc, char** argv) {
  CLI::App app{"tma-refly: a recorded window re-flown in closed loop, simulated fuel against the recorded estimates"};
  tma::refly::ReflyOptions o;
  tma::refly::ReflyCli cli(app, o);
  std::string from, to;
  bool quiet = false;
  app.add_option("--from", from, "window start: ISO 8601 UTC (2020-03-02T14:00:00Z) or epoch s")->required();
  app.add_option("--to", to, "window end (exclusive), same forms")->required();
  app.add_flag("--quiet", quiet, "no per-update progress lines on stderr");
  CLI11_PARSE(app, argc, argv);
  if (const std::string error = cli.finish(); !error.empty()) {
    std::cerr << "tma-refly: " << error << "\n";
    return 2;
  }
  const auto f = tma::traffic::parse_time_bound(from), t = tma::traffic::parse_time_bound(to);
  if (!f || !t) {
    std::cerr << "tma-refly: --" << (!f ? "from '" + from : "to '" + to) << "' is not a time (ISO 8601 UTC or epoch s)\n";
    return 2;
  }
  if (*t <= *f) {
    std::cerr << "tma-refly: --to must be after --from\n";
    return 2;
  }
  o.from_s = *f;
  o.to_s = *t;
  try {
    return tma::refly::run_refly_tool(o, std::cout, quiet ? nullptr : &std::cerr);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
