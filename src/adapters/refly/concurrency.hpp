#pragma once
/// @file concurrency.hpp
/// @brief A day's concurrency: how many recorded flights were active in the TMA in each bin
/// (a minute by default), the series tma-study chooses its windows from. "Active in a bin"
/// is the same rule a re-flown window uses (traffic::WindowSelect::Active), so a window's
/// peak bin never counts fewer flights than the window flies at once.
#include <vector>

#include "adapters/traffic/tma_clip.hpp"

namespace tma::refly {

struct ConcurrencySeries {
  double from_s = 0;        ///< UTC start of bin 0
  double bin_s = 60;        ///< bin length
  std::vector<int> active;  ///< flights in the TMA at some time in [from + k bin, from + (k + 1) bin)

  double bin_start_s(int k) const { return from_s + k * bin_s; }
};

/// The series over [from_s, to_s) in bins of `bin_s` (> 0); a last partial bin is dropped.
ConcurrencySeries concurrency(const std::vector<traffic::TmaPassage>& passages, double from_s, double to_s,
                              double bin_s = 60);

/// The 24 hours, starting on a whole UTC hour, in which most passages entered the TMA: the
/// day a study looks at when none is given. An airport's local day need not be a UTC day
/// (the SFO day runs 08:00 to 08:00 UTC), and a data set's stray tracks from other days
/// (about 4 % of the SFO SWIM day) do not stretch it. Ties: the earliest. Returns its start;
/// throws std::invalid_argument when there are no passages.
double busiest_day_start_s(const std::vector<traffic::TmaPassage>& passages);

} // namespace tma::refly
