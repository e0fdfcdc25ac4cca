#pragma once
/// @file study_totals.hpp
/// @brief The study's totals table: one row per window and one over all of them, each the
/// sum of its per-flight rows (refly::sum_rows), so the table adds up by construction, with
/// CO2 at the report's 3.16 kg per kg of fuel.
#include <ostream>
#include <string>
#include <vector>

#include "refly_table.hpp"

namespace tma::study {

/// A window's per-flight rows, as its table has them.
struct WindowRows {
  std::string label;  ///< "quiet 1"
  double from_s = 0, to_s = 0;
  std::vector<refly::ReflyRow> rows;
};

struct TotalsRow {
  std::string label;
  double from_s = 0, to_s = 0;
  refly::ReflyTotals totals;
};

struct StudyTotals {
  std::vector<TotalsRow> windows;
  refly::ReflyTotals all;  ///< over every window's rows
};

StudyTotals study_totals(const std::vector<WindowRows>& windows);

void write_totals_csv(const std::string& path, const StudyTotals& totals);
void write_totals_markdown(std::ostream& out, const StudyTotals& totals);

} // namespace tma::study
