#pragma once
/// @file signal_watch.hpp
/// @brief SIGINT/SIGTERM as a stop request, with no signal handler at all: the signals are
/// blocked in every thread and one thread takes them with sigwait(), so the code that runs
/// on a signal is ordinary code (it may lock, log and notify) and nothing async-signal-unsafe
/// can run inside a handler.
///
/// Construct it first in main(), before any other thread (DDS, thread pool) starts, so
/// that every thread inherits the blocked mask.
#include <atomic>
#include <functional>
#include <thread>

namespace tma::service {

class SignalWatch {
 public:
  /// Blocks SIGINT and SIGTERM in the calling thread (and so in threads started later) and
  /// starts the waiting thread; `on_signal` runs on it with the signal number.
  explicit SignalWatch(std::function<void(int signal)> on_signal);
  /// Wakes and joins the waiting thread; the signals stay blocked.
  ~SignalWatch();
  SignalWatch(const SignalWatch&) = delete;
  SignalWatch& operator=(const SignalWatch&) = delete;

 private:
  std::function<void(int)> on_signal_;
  std::atomic<bool> closing_{false};
  std::thread thread_;
};

} // namespace tma::service
