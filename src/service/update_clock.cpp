#include "update_clock.hpp"

#include <stdexcept>

namespace tma::service {

UpdateClock::UpdateClock(std::chrono::nanoseconds period, Time start) : period_(period), start_(start) {
  if (period.count() <= 0) throw std::invalid_argument("UpdateClock: the period must be positive");
}

UpdateClock::Tick UpdateClock::next(Time now) {
  std::uint64_t k = next_index_;
  if (now > at(k)) {
    // The first tick at or after now: ceil((now - start) / period).
    const auto since = (now - start_).count();
    k = static_cast<std::uint64_t>((since + period_.count() - 1) / period_.count());
  }
  Tick t;
  t.index = k;
  t.at = at(k);
  t.skipped = k - next_index_;
  skipped_total_ += t.skipped;
  next_index_ = k + 1;
  return t;
}

} // namespace tma::service
