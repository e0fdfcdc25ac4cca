#pragma once
/// @file conflict_probe.hpp
/// @brief Predicted conflicts between advisories: two aircraft whose predicted trajectories
/// lose separation (SPEC C7) at the same step of the horizon are both flagged.
#include <vector>

#include "adapters/dds/messages.hpp"
#include "core/model_settings.hpp"

namespace tma::service {

/// Sets flags.predicted_conflict on each advisory in conflict; returns how many are.
int mark_predicted_conflicts(std::vector<dds::AdvisoryMessage>& advisories, const SeparationMinima& minima);

} // namespace tma::service
