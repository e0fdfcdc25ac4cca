#pragma once
/// @file update_clock.hpp
/// @brief Drift-free update ticks: tick k is at start + k * period on the steady clock,
/// computed from absolute times rather than by sleeping a period after each update, so
/// solve times and scheduling jitter never accumulate. A tick already past when the loop
/// asks (the loop fell behind) is skipped and counted, never run late in a burst.
#include <chrono>
#include <cstdint>

namespace tma::service {

class UpdateClock {
 public:
  using Time = std::chrono::steady_clock::time_point;

  struct Tick {
    std::uint64_t index = 0;  ///< k: the update number
    Time at;                  ///< start + k * period
    std::uint64_t skipped = 0;  ///< ticks passed over to reach this one
  };

  /// `period` is the wall-clock update interval (model interval / rate).
  UpdateClock(std::chrono::nanoseconds period, Time start);

  /// The first tick not yet returned whose time is at or after `now` (the caller sleeps
  /// until Tick::at); ticks before `now` that were never returned are skipped.
  Tick next(Time now);

  Time at(std::uint64_t index) const { return start_ + period_ * static_cast<std::int64_t>(index); }
  std::chrono::nanoseconds period() const { return period_; }
  std::uint64_t skipped_total() const { return skipped_total_; }

 private:
  std::chrono::nanoseconds period_;
  Time start_;
  std::uint64_t next_index_ = 0;
  std::uint64_t skipped_total_ = 0;
};

} // namespace tma::service
