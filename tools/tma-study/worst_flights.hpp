#pragma once
/// @file worst_flights.hpp
/// @brief Which flights of a window make its outlier figure: the flown ones with the lowest
/// saving %, the column the report's per-flight table ranks by, and the reason each did worse.
#include <cstddef>
#include <string>
#include <vector>

#include "refly_table.hpp"

namespace tma::study {

/// Indices of up to `n` flown rows with a saving, lowest saving first (ties: more extra kg
/// first). Rows without a recorded mean (no saving) and rows not flown are never chosen.
std::vector<std::size_t> worst_rows(const std::vector<refly::ReflyRow>& rows, int n);

/// The row's "where the fuel went" note; for a flight that did not do worse, says so.
std::string worse_reason(const refly::ReflyRow& row);

} // namespace tma::study
