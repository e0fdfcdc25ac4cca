#pragma once
/// @file study_run.hpp
/// @brief What tma-study does, callable from tests (issue 16 part 4): read a data set once,
/// compute the day's concurrency, choose the report's window types from it, re-fly each
/// window in closed loop (tma-refly's run), and write the tables, the totals and the
/// pictures.
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "adapters/refly/concurrency.hpp"
#include "adapters/refly/study_windows.hpp"
#include "refly_run.hpp"

namespace tma::study {

struct StudyOptions {
  refly::ReflyOptions refly;            ///< data set, airport, solver...; its window and out_dir are set per window
  std::optional<double> day_from_s;     ///< the span concurrency is computed over; default the busiest UTC day
  std::optional<double> day_to_s;
  refly::WindowChoiceSettings choice;
  int windows = 4;                      ///< how many of quiet 1, busy 1, quiet 2, busy 2 to fly
  int worst_flights = 5;                ///< flights in each window's outlier figure
  std::string out_dir = "out/study";
  bool progress_bar = false;            ///< redraw one line (a terminal); false: plain lines
};

/// One window flown, or why it could not be.
struct WindowRun {
  refly::StudyWindow window;
  std::string dir;                      ///< its folder under out_dir
  bool flown = false;
  std::string error;                    ///< when not flown
  refly::ReflyRun run;
};

struct StudyResult {
  refly::ConcurrencySeries series;
  std::vector<WindowRun> windows;
  double wall_s = 0;
};

/// Runs the study and writes its files; progress and the summary go to `out`. Throws what
/// the loaders throw (a bad file, no flight in the data). A window that cannot be flown is
/// recorded with its reason and the others go on.
StudyResult run_study(const StudyOptions& options, std::ostream& out);

} // namespace tma::study
