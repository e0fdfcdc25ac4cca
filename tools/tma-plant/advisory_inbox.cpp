#include "advisory_inbox.hpp"

#include <algorithm>
#include <cmath>

namespace tma::plant {

void AdvisoryInbox::put(dds::AdvisoryMessage&& a) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // By arrival, not by update number: a restarted service counts updates from zero again.
    latest_[a.id] = std::move(a);
  }
  cv_.notify_all();
}

void AdvisoryInbox::remove(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  latest_.erase(id);
}

void AdvisoryInbox::put_status(dds::StatusMessage&& s) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.updates;
    stats_.deadline_met += s.deadline_met ? 1 : 0;
    stats_.fallback_advisories += s.fallback_advisories;
    stats_.solve_ms_sum += s.solve_ms;
    stats_.solve_ms_max = std::max(stats_.solve_ms_max, s.solve_ms);
    status_ = std::move(s);
  }
  cv_.notify_all();
}

void AdvisoryInbox::set_service_alive(int writers) {
  std::lock_guard<std::mutex> lock(mutex_);
  alive_ = writers;
}

bool AdvisoryInbox::wait_for_advisories(const std::vector<std::string>& ids, std::uint32_t update, SteadyTime until) {
  std::unique_lock<std::mutex> lock(mutex_);
  return cv_.wait_until(lock, until, [&] {
    return std::all_of(ids.begin(), ids.end(), [&](const std::string& id) {
      const auto it = latest_.find(id);
      return it != latest_.end() && it->second.update == update;
    });
  });
}

bool AdvisoryInbox::wait_for_status(std::uint32_t update, SteadyTime until) {
  std::unique_lock<std::mutex> lock(mutex_);
  return cv_.wait_until(lock, until, [&] { return status_ && status_->update == update; });
}

std::optional<dds::AdvisoryMessage> AdvisoryInbox::latest(const std::string& id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = latest_.find(id);
  if (it == latest_.end()) return std::nullopt;
  return it->second;
}

std::optional<dds::StatusMessage> AdvisoryInbox::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

ServiceStats AdvisoryInbox::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

int AdvisoryInbox::service_alive() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return alive_;
}

std::optional<Control> control_at(const dds::AdvisoryMessage& a, double time_s) {
  if (!(a.step_s > 0.0) || a.trajectory.empty()) return std::nullopt;
  const double steps = (time_s - a.valid_from_s) / a.step_s;
  const long k = std::lround(steps);
  if (std::fabs(steps - static_cast<double>(k)) > 1e-3) return std::nullopt;  // not on the plan's grid
  if (k < 0 || k >= static_cast<long>(a.trajectory.size())) return std::nullopt;
  return a.trajectory[static_cast<std::size_t>(k)].control;
}

} // namespace tma::plant
