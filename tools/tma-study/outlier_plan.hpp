#pragma once
/// @file outlier_plan.hpp
/// @brief The report's outlier figure for a window: its worst flights on one plan view, each
/// in its own colour, the recorded track dashed and the simulated one solid, with a panel
/// that gives each one's fuel, saving and the reason it did worse ("where the fuel went").
#include <string>
#include <vector>

#include "core/airport.hpp"
#include "plot_geometry.hpp"

namespace tma::study {

struct OutlierFlight {
  std::string id, type, role, outcome;
  double fs_kg = 0, mean_kg = 0, saving_pct = 0;
  std::string reason;
  std::vector<plot::Point> recorded_m, simulated_m;  ///< local frame, metres
};

/// Writes `<base>.png` and `<base>.svg`.
void render_outliers(const Airport& airport, const std::vector<OutlierFlight>& flights, const std::string& title,
                     const std::string& subtitle, const std::string& base, int width_px = 1700, int height_px = 1100);

} // namespace tma::study
