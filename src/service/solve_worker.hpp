#pragma once
/// @file solve_worker.hpp
/// @brief The controller on its own thread, so the update loop keeps its deadlines whatever
/// a solve takes: the loop hands over a job, waits for the result until the publication
/// deadline, and publishes fallbacks if it is not there (ARCHITECTURE decision 5). A result
/// that arrives late is dropped, and no new job starts while one is running. The controller
/// is touched by this thread only.
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/mpc_controller.hpp"

namespace tma::service {

struct SolveJob {
  std::uint32_t update = 0;
  std::vector<ActiveAircraft> aircraft;
  std::optional<SteadyTime> deadline;  ///< the optimiser's budget (anytime stop); none: run to J_max
  bool new_run = false;  ///< forget the controller's plans first (MpcController::forget_plans)
};

struct SolveOutcome {
  std::uint32_t update = 0;
  UpdateResult result;
  std::string error;  ///< an exception from the controller, turned into a failed status
};

class SolveWorker {
 public:
  explicit SolveWorker(std::unique_ptr<MpcController> controller);
  /// Joins the thread after the solve in progress (bounded by its deadline) ends.
  ~SolveWorker();
  SolveWorker(const SolveWorker&) = delete;
  SolveWorker& operator=(const SolveWorker&) = delete;

  /// Starts a solve; false when the previous one is still running.
  bool submit(SolveJob job);

  /// The outcome of the job of `update`, waiting until `until` (none: without limit); empty
  /// when it is not done by then.
  std::optional<SolveOutcome> wait(std::uint32_t update, std::optional<SteadyTime> until);

  const std::string& backend_name() const { return backend_name_; }

 private:
  void run();

  std::unique_ptr<MpcController> controller_;
  std::string backend_name_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<SolveJob> job_;          ///< waiting to start
  bool running_ = false;
  std::optional<SolveOutcome> outcome_;  ///< the last finished job's
  bool closing_ = false;
  std::thread thread_;
};

} // namespace tma::service
