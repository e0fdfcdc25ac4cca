#pragma once
/// @file study_windows.hpp
/// @brief The report's four window types chosen from a day's own concurrency (issue 16
/// part 4): low-density windows, never 5 or more aircraft active in any bin, and the
/// busiest windows. Pure arithmetic on the series, so a synthetic series has a known answer.
#include <string>
#include <vector>

#include "concurrency.hpp"

namespace tma::refly {

enum class WindowKind { Quiet, Busy };
const char* to_string(WindowKind kind);

struct WindowChoiceSettings {
  int quiet_minutes = 30;  ///< a low-density window's length
  int busy_minutes = 60;   ///< a busy window's length
  int quiet_below = 5;     ///< a low-density window has fewer aircraft than this active in every bin
  int quiet_count = 2;
  int busy_count = 2;
};

struct StudyWindow {
  WindowKind kind = WindowKind::Quiet;
  int rank = 1;               ///< 1 = the first chosen of its kind
  int first_bin = 0, bins = 0;
  double from_s = 0, to_s = 0;
  double mean_active = 0;     ///< aircraft active per bin, on average
  int peak_active = 0;
  std::string why;            ///< the rule that chose it, with its figures

  std::string label() const;  ///< "quiet 1", "busy 2"
};

/// Busy windows first: the window of `busy_minutes` with the most aircraft-bins (ties: the
/// earliest), then the next that overlaps none chosen. Then the quiet windows: of those whose
/// every bin has fewer than `quiet_below` aircraft and at least one has any, the one with the
/// most aircraft-bins (the most flights to compare while staying low-density), not
/// overlapping any chosen. When no window stays under the bound, the least loaded window that
/// has traffic is taken and its `why` says so. Windows start on whole bins and lie inside
/// the series. Returned as quiet 1, busy 1, quiet 2, busy 2 (the order a `--windows N` keeps),
/// fewer when the day has no room for more.
std::vector<StudyWindow> choose_windows(const ConcurrencySeries& series, const WindowChoiceSettings& settings);

} // namespace tma::refly
