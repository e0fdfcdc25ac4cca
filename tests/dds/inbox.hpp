#pragma once
/// @file inbox.hpp
/// @brief Test helper: what a Reader's handlers deliver (on the WaitSet thread), collected
/// under a mutex, with a bounded wait for a condition on it.
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <vector>

namespace tma::testing {

template <class T>
class Inbox {
 public:
  void push(T v) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      items_.push_back(std::move(v));
    }
    cv_.notify_all();
  }
  /// Waits until `done(items)` holds or the timeout passes; returns whether it held.
  bool wait_until(const std::function<bool(const std::vector<T>&)>& done, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, timeout, [&] { return done(items_); });
  }
  bool wait_for_count(std::size_t n, std::chrono::milliseconds timeout) {
    return wait_until([n](const std::vector<T>& v) { return v.size() >= n; }, timeout);
  }
  std::vector<T> items() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return items_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<T> items_;
};

}  // namespace tma::testing
