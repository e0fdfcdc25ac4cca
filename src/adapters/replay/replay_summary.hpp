#pragma once
/// @file replay_summary.hpp
/// @brief The final account of a replay: what the data set held, what was rejected and why,
/// what was published, and how long it took.
#include <cstddef>
#include <string>
#include <vector>

#include "adapters/traffic/rejection_log.hpp"
#include "replay_plan.hpp"
#include "replay_schedule.hpp"

namespace tma::replay {

/// What the publishing loop did.
struct PublishCounts {
  std::size_t frames = 0;
  std::size_t samples = 0;        ///< written
  std::size_t failed = 0;         ///< refused by the writer (counted, logged)
  std::size_t disposed = 0;
  std::size_t flights_started = 0;  ///< flights with at least one sample written
  double first_time_s = 0;        ///< recorded time of the first and last frame published
  double last_time_s = 0;
  double wall_s = 0;
  bool stopped = false;           ///< by SIGINT/SIGTERM before the end
};

struct ReplaySummary {
  std::size_t flights_read = 0;
  std::size_t records = 0;
  std::size_t flights_cleaned = 0;
  std::size_t passages = 0;       ///< flights that entered the TMA on the whole data set
  traffic::RejectionLog read_rejections;
  traffic::RejectionLog cleaning_rejections;
  PlanCounts plan;
  std::size_t flights_planned = 0;
  std::size_t arrivals = 0;
  std::size_t departures = 0;
  std::size_t surrogate_types = 0;  ///< types flown with another type's mass
  PublishCounts published;
};

/// Counts the plan's flights by role into the summary.
void count_plan(const ReplayPlan& plan, ReplaySummary& summary);

/// Several lines, each "label: values", ending with a newline.
std::string format_summary(const ReplaySummary& s);

} // namespace tma::replay
