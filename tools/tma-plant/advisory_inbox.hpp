#pragma once
/// @file advisory_inbox.hpp
/// @brief What tma-plant receives from the service, filled by the DDS readers' threads:
/// the latest advisory per aircraft, the latest status, and whether the service is alive.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "adapters/dds/messages.hpp"

namespace tma::plant {

using SteadyTime = std::chrono::steady_clock::time_point;

/// The service's updates as the plant saw them (ServiceStatus).
struct ServiceStats {
  int updates = 0;
  int deadline_met = 0;
  int fallback_advisories = 0;
  double solve_ms_sum = 0;
  double solve_ms_max = 0;
};

class AdvisoryInbox {
 public:
  void put(dds::AdvisoryMessage&& a);
  void remove(const std::string& id);
  void put_status(dds::StatusMessage&& s);
  void set_service_alive(int writers);

  /// Waits until every id has an advisory of `update`, or `until`.
  bool wait_for_advisories(const std::vector<std::string>& ids, std::uint32_t update, SteadyTime until);
  /// Waits until the status of `update` has arrived, or `until`.
  bool wait_for_status(std::uint32_t update, SteadyTime until);

  std::optional<dds::AdvisoryMessage> latest(const std::string& id) const;
  std::optional<dds::StatusMessage> status() const;
  int service_alive() const;
  ServiceStats stats() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::map<std::string, dds::AdvisoryMessage> latest_;
  std::optional<dds::StatusMessage> status_;
  int alive_ = 0;
  ServiceStats stats_;
};

/// The control an advisory gives for the step that starts at `time_s` (its plan is a schedule
/// from valid_from_s in steps of step_s), or none when its plan does not cover that step.
std::optional<Control> control_at(const dds::AdvisoryMessage& a, double time_s);

} // namespace tma::plant
