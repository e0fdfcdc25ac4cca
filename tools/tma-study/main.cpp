/// tma-study: the report's fuel study on a recorded day (issue 16 part 4). The day's
/// concurrency chooses two low-density and two busy windows; each is re-flown in closed loop
/// (tma-refly's run) and its flights' simulated fuel set against the recorded estimates;
/// tables, totals with CO2, a concurrency plot, fuel bar charts and outlier plan views.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "adapters/traffic/utc_time.hpp"
#include "refly_cli.hpp"
#include "study_run.hpp"

int main(int argc, char** argv) {
  CLI::App app{"tma-study: the report's fuel study on a recorded day: quiet and busy windows chosen from the day's "
               "concurrency, each re-flown in closed loop against the recorded fuel estimates"};
  tma::study::StudyOptions o;
  o.refly.out_dir = o.out_dir;
  tma::refly::ReflyCli cli(app, o.refly);
  std::string from, to;
  app.add_option("--from", from, "start of the span the windows are chosen from (default: the 24 h from a whole UTC hour "
                                 "in which most flights entered the TMA)");
  app.add_option("--to", to, "end of that span (default: a day after its start)");
  app.add_option("--windows", o.windows, "windows to fly, in the order quiet 1, busy 1, quiet 2, busy 2")
      ->check(CLI::Range(1, 4))
      ->capture_default_str();
  app.add_option("--quiet-minutes", o.choice.quiet_minutes, "length of a low-density window, min")
      ->check(CLI::Range(5, 720))
      ->capture_default_str();
  app.add_option("--busy-minutes", o.choice.busy_minutes, "length of a busy window, min")
      ->check(CLI::Range(5, 720))
      ->capture_default_str();
  app.add_option("--quiet-below", o.choice.quiet_below,
                 "a low-density window has fewer than this many aircraft active in every minute")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--worst", o.worst_flights, "flights in each window's outlier figure")
      ->check(CLI::Range(1, 20))
      ->capture_default_str();
  bool plain = false, verbose = false;
  app.add_flag("--verbose", verbose, "log each window's type models (info)");
  app.add_flag("--plain-progress", plain, "progress as plain lines even on a terminal");
  CLI11_PARSE(app, argc, argv);
  if (const std::string error = cli.finish(); !error.empty()) {
    std::cerr << "tma-study: " << error << "\n";
    return 2;
  }
  if (!from.empty() && !(o.day_from_s = tma::traffic::parse_time_bound(from))) {
    std::cerr << "tma-study: --from '" << from << "' is not a time (ISO 8601 UTC or epoch s)\n";
    return 2;
  }
  if (!to.empty() && !(o.day_to_s = tma::traffic::parse_time_bound(to))) {
    std::cerr << "tma-study: --to '" << to << "' is not a time (ISO 8601 UTC or epoch s)\n";
    return 2;
  }
  if (o.day_to_s && !o.day_from_s) {
    std::cerr << "tma-study: --to needs --from\n";
    return 2;
  }
  if (o.day_from_s && o.day_to_s && *o.day_to_s <= *o.day_from_s) {
    std::cerr << "tma-study: --to must be after --from\n";
    return 2;
  }
  o.out_dir = o.refly.out_dir;
  // Each window loads its types again; their model lines (info) would bury the progress.
  // Surrogates stay visible (warnings), and every row's model is in the tables.
  spdlog::set_level(verbose ? spdlog::level::info : spdlog::level::warn);
  o.progress_bar = !plain && isatty(fileno(stdout)) == 1;
  try {
    tma::study::run_study(o, std::cout);
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
