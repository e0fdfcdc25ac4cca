#include "worst_flights.hpp"

#include <algorithm>
#include <cmath>

namespace tma::study {

std::vector<std::size_t> worst_rows(const std::vector<refly::ReflyRow>& rows, int n) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].simulated && std::isfinite(rows[i].saving_pct)) idx.push_back(i);
  }
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    if (rows[a].saving_pct != rows[b].saving_pct) return rows[a].saving_pct < rows[b].saving_pct;
    return rows[a].fs_kg - rows[a].mean_kg > rows[b].fs_kg - rows[b].mean_kg;
  });
  if (idx.size() > static_cast<std::size_t>(std::max(n, 0))) idx.resize(static_cast<std::size_t>(std::max(n, 0)));
  return idx;
}

std::string worse_reason(const refly::ReflyRow& r) {
  if (!r.where.empty()) return r.where;
  return "did not do worse: burnt less than the recorded mean";
}

} // namespace tma::study
