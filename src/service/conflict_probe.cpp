#include "conflict_probe.hpp"

#include <algorithm>
#include <cmath>

#include "core/separation.hpp"

namespace tma::service {

namespace {

/// Steps are paired by time, not by index: the samples of one update may be of different
/// ages, so their plans start at different times.
bool in_conflict(const std::vector<dds::PlanStepMessage>& a, const std::vector<dds::PlanStepMessage>& b,
                 const SeparationMinima& minima) {
  for (const dds::PlanStepMessage& p : a) {
    for (const dds::PlanStepMessage& q : b) {
      if (std::fabs(p.time_s - q.time_s) < 1e-6 && !separated(minima, p.state, q.state)) return true;
    }
  }
  return false;
}

}  // namespace

int mark_predicted_conflicts(std::vector<dds::AdvisoryMessage>& advisories, const SeparationMinima& minima) {
  for (std::size_t i = 0; i < advisories.size(); ++i) {
    for (std::size_t j = i + 1; j < advisories.size(); ++j) {
      if (in_conflict(advisories[i].trajectory, advisories[j].trajectory, minima)) {
        advisories[i].flags.predicted_conflict = true;
        advisories[j].flags.predicted_conflict = true;
      }
    }
  }
  return static_cast<int>(std::count_if(advisories.begin(), advisories.end(),
                                        [](const dds::AdvisoryMessage& a) { return a.flags.predicted_conflict; }));
}

} // namespace tma::service
