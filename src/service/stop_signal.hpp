#pragma once
/// @file stop_signal.hpp
/// @brief A stop request the update loop's waits can be woken by. request() is called from
/// ordinary threads (the signal-waiting thread of signal_watch.hpp, a test), never from a
/// signal handler.
#include <chrono>
#include <condition_variable>
#include <mutex>

namespace tma::service {

class StopSignal {
 public:
  void request() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    cv_.notify_all();
  }
  bool requested() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return stop_;
  }
  /// Sleeps until `t` or a stop request; returns true when stopped.
  template <class Clock, class Duration>
  bool wait_until(const std::chrono::time_point<Clock, Duration>& t) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_until(lock, t, [this] { return stop_; });
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool stop_ = false;
};

} // namespace tma::service
