#pragma once
/// @file fuel_bars.hpp
/// @brief A window's fuel per flight: the simulated F_s beside the recorded mean of F_1 and
/// F_2 (a whisker from F_1 to F_2), every row of the window's table in its order; flights not
/// flown, not finished in the window or that lost separation are marked, never left out.
#include <string>
#include <vector>

#include "refly_table.hpp"

namespace tma::study {

/// Writes `<base>.png` and `<base>.svg`; more than 36 flights go on panels stacked one
/// above the other.
void render_fuel_bars(const std::vector<refly::ReflyRow>& rows, const std::string& title, const std::string& subtitle,
                      const std::string& base);

} // namespace tma::study
