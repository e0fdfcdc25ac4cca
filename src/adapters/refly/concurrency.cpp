#include "concurrency.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "adapters/traffic/passage_window.hpp"

namespace tma::refly {

ConcurrencySeries concurrency(const std::vector<traffic::TmaPassage>& passages, double from_s, double to_s,
                              double bin_s) {
  if (!(bin_s > 0)) throw std::invalid_argument("concurrency: the bin must be longer than 0 s");
  ConcurrencySeries c;
  c.from_s = from_s;
  c.bin_s = bin_s;
  const int bins = to_s > from_s ? static_cast<int>(std::floor((to_s - from_s) / bin_s + 1e-9)) : 0;
  c.active.assign(static_cast<std::size_t>(bins), 0);
  for (const traffic::TmaPassage& p : passages) {
    // The bins this passage is active in: exit >= bin start and entry < bin end.
    const int first = std::max(0, static_cast<int>(std::floor((p.entry_time_s - from_s) / bin_s)));
    for (int k = first; k < bins; ++k) {
      const traffic::TimeWindow w{c.bin_start_s(k), c.bin_start_s(k + 1)};
      if (p.entry_time_s >= *w.to_s) break;
      if (traffic::in_window(p, w, traffic::WindowSelect::Active)) ++c.active[static_cast<std::size_t>(k)];
    }
  }
  return c;
}

double busiest_day_start_s(const std::vector<traffic::TmaPassage>& passages) {
  if (passages.empty()) throw std::invalid_argument("no flight entered the TMA: no day to study");
  constexpr double kHour = 3600, kDay = 86400;
  std::vector<double> entries;
  for (const traffic::TmaPassage& p : passages) entries.push_back(p.entry_time_s);
  std::sort(entries.begin(), entries.end());
  // Every whole hour from the first entry's to the last's (a few hundred for a day's data).
  const double first = std::floor(entries.front() / kHour) * kHour, last = entries.back();
  double best = first;
  long most = 0;
  for (double start = first; start <= last; start += kHour) {
    const long n = std::lower_bound(entries.begin(), entries.end(), start + kDay) -
                   std::lower_bound(entries.begin(), entries.end(), start);
    if (n > most) {  // strict: ties keep the earliest
      best = start;
      most = n;
    }
  }
  return best;
}

} // namespace tma::refly
