#pragma once
/// @file progress_bar.hpp
/// @brief The study's progress: which window of how many, and the closed loop's step and
/// aircraft in the air. On a terminal one line redrawn in place; otherwise (a log, a pipe)
/// plain lines at the window's start, every quarter of its steps and its end, so a log
/// stays short and readable.
#include <chrono>
#include <ostream>
#include <string>

#include "core/plant_result.hpp"

namespace tma::study {

class ProgressBar {
 public:
  /// `redraw`: a terminal (carriage returns); false: plain lines.
  ProgressBar(std::ostream& out, bool redraw, int windows);

  /// A window starts: its label, the flights it flies and at most how many steps.
  void begin_window(int index, const std::string& label, int flights, int max_steps);
  void step(const StepLog& log);
  /// The window is done (it may end before max_steps, when every flight finished).
  void end_window(const std::string& result);

  /// The bar of a share done, `width` cells: "[#####-----]".
  static std::string bar(double share, int width);

 private:
  void draw(const StepLog& log);

  std::ostream& out_;
  bool redraw_;
  int windows_;
  int index_ = 0, flights_ = 0, max_steps_ = 1, next_quarter_ = 1;
  std::string label_;
  std::chrono::steady_clock::time_point start_;
};

} // namespace tma::study
