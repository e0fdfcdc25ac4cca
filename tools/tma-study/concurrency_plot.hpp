#pragma once
/// @file concurrency_plot.hpp
/// @brief The day's concurrency (aircraft active in the TMA per bin) against UTC time, with
/// the low-density bound and the study's chosen windows shaded and labelled.
#include <string>
#include <vector>

#include "adapters/refly/concurrency.hpp"
#include "adapters/refly/study_windows.hpp"

namespace tma::study {

/// Writes `<base>.png` and `<base>.svg`.
void render_concurrency(const refly::ConcurrencySeries& series, const std::vector<refly::StudyWindow>& windows,
                        int quiet_below, const std::string& title, const std::string& base, int width_px = 1600,
                        int height_px = 640);

} // namespace tma::study
