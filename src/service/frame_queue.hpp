#pragma once
/// @file frame_queue.hpp
/// @brief Frames of a lockstep source, in arrival order, from the DDS reader's thread to the
/// update loop.
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>

#include "adapters/dds/messages.hpp"

namespace tma::service {

class FrameQueue {
 public:
  void push(dds::FrameMessage f) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      frames_.push_back(std::move(f));
    }
    cv_.notify_all();
  }
  /// The oldest frame not yet taken, waiting until `until`.
  std::optional<dds::FrameMessage> pop(std::chrono::steady_clock::time_point until) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!cv_.wait_until(lock, until, [this] { return !frames_.empty(); })) return std::nullopt;
    dds::FrameMessage f = std::move(frames_.front());
    frames_.pop_front();
    return f;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<dds::FrameMessage> frames_;
};

} // namespace tma::service
