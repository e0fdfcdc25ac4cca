#pragma once
/// @file thread_pool.hpp
/// @brief A fixed pool of worker threads running static, contiguous chunks of an index
/// range. Chunks never share an output element, so results do not depend on thread count.
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace tma {

class ThreadPool {
 public:
  /// @param threads worker count; 0 means std::thread::hardware_concurrency()
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  /// Calls fn(begin, end) on disjoint chunks covering [0, count); returns when all are done.
  void parallel_for(int count, const std::function<void(int, int)>& fn);

 private:
  void worker_loop(int index);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_cv_;
  std::condition_variable done_cv_;
  const std::function<void(int, int)>* job_ = nullptr;
  int job_count_ = 0;
  unsigned generation_ = 0;
  int pending_ = 0;
  bool stopping_ = false;
};

} // namespace tma
