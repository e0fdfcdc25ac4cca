#include "passage_window.hpp"

#include <limits>

namespace tma::traffic {

bool in_window(const TmaPassage& p, const TimeWindow& w, WindowSelect select) {
  constexpr double kOpen = std::numeric_limits<double>::infinity();
  const double from = w.from_s.value_or(-kOpen), to = w.to_s.value_or(kOpen);
  if (select == WindowSelect::Entered) return p.entry_time_s >= from && p.entry_time_s < to;
  return p.exit_time_s >= from && p.entry_time_s < to;
}

} // namespace tma::traffic
