#include "solve_worker.hpp"

#include <exception>

namespace tma::service {

SolveWorker::SolveWorker(std::unique_ptr<MpcController> controller)
    : controller_(std::move(controller)), backend_name_(controller_->backend().name()),
      thread_([this] { run(); }) {}

SolveWorker::~SolveWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

bool SolveWorker::submit(SolveJob job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (running_ || job_) return false;
    job_ = std::move(job);
    outcome_.reset();
  }
  cv_.notify_all();
  return true;
}

std::optional<SolveOutcome> SolveWorker::wait(std::uint32_t update, std::optional<SteadyTime> until) {
  std::unique_lock<std::mutex> lock(mutex_);
  auto done = [&] { return outcome_ && outcome_->update == update; };
  if (until) {
    if (!cv_.wait_until(lock, *until, done)) return std::nullopt;
  } else {
    cv_.wait(lock, done);
  }
  return outcome_;
}

void SolveWorker::run() {
  for (;;) {
    SolveJob job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [this] { return closing_ || job_.has_value(); });
      if (closing_) return;
      job = std::move(*job_);
      job_.reset();
      running_ = true;
    }
    SolveOutcome out;
    out.update = job.update;
    try {
      if (job.new_run) controller_->forget_plans();
      out.result = controller_->update(job.update, job.aircraft, job.deadline);
    } catch (const std::exception& e) {
      // A bad problem must not take the service down: the loop publishes fallbacks.
      out.result.status = BackendStatus::failure(e.what());
      out.error = e.what();
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      outcome_ = std::move(out);
      running_ = false;
    }
    cv_.notify_all();
  }
}

} // namespace tma::service
