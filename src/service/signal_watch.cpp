#include "signal_watch.hpp"

#include <pthread.h>
#include <signal.h>

#include <stdexcept>

namespace tma::service {

namespace {

sigset_t stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

}  // namespace

SignalWatch::SignalWatch(std::function<void(int)> on_signal) : on_signal_(std::move(on_signal)) {
  const sigset_t set = stop_signals();
  if (pthread_sigmask(SIG_BLOCK, &set, nullptr) != 0) throw std::runtime_error("cannot block SIGINT/SIGTERM");
  thread_ = std::thread([this] {
    const sigset_t wait_set = stop_signals();
    for (;;) {
      int sig = 0;
      if (sigwait(&wait_set, &sig) != 0) continue;
      if (closing_) return;  // our own wake-up from the destructor
      if (on_signal_) on_signal_(sig);
    }
  });
}

SignalWatch::~SignalWatch() {
  closing_ = true;
  // Directed at the waiting thread, where the blocked signal is taken by sigwait.
  pthread_kill(thread_.native_handle(), SIGTERM);
  thread_.join();
}

} // namespace tma::service
