#pragma once
/// @file plot_run.hpp
/// @brief What tma-plot does, callable from tests: read a run, write plan.{png,svg} and
/// profile.{png,svg}.
#include <ostream>
#include <string>

#include "plot_input.hpp"

namespace tma::plot {

struct PlotOptions {
  PlotInputPaths input;
  std::string out_dir;  ///< empty: the run folder
  int plan_width_px = 1640, plan_height_px = 1300;
  int profile_width_px = 1600, profile_height_px = 1100;
};

/// Writes the four pictures and says where on `out`; a problem with an input file goes to
/// `err` naming the file and line or key. Returns the exit code: 0, or 2 on an error.
int run_plot(const PlotOptions& options, std::ostream& out, std::ostream& err);

} // namespace tma::plot
