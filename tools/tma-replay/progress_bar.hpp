#pragma once
/// @file progress_bar.hpp
/// @brief One line on stderr, redrawn in place: how far through the window the replay is,
/// the recorded time, the aircraft now published and the samples so far. Off when asked,
/// and when stderr is not a terminal (a log file would fill with carriage returns).
#include <chrono>
#include <cstddef>

namespace tma::tools {

class ProgressBar {
 public:
  /// Recorded times of the window's start and end.
  ProgressBar(bool enabled, double start_s, double end_s);
  /// Redraws at most every 100 ms of wall time, unless `force`.
  void update(double time_s, std::size_t aircraft, std::size_t samples, bool force = false);
  /// Ends the line, so that what follows starts on its own.
  void finish();

 private:
  bool enabled_;
  double start_s_;
  double end_s_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_draw_{};
};

} // namespace tma::tools
