#pragma once
/// @file plan_quality.hpp
/// @brief How good a chosen plan is, measured apart from the optimiser that chose it
/// (issue 21 item 1): the plan flown in winds the optimiser never saw, so that solver
/// settings (particles, J_max, schedules, stopping rules) compare by what they deliver.
#include <cstdint>
#include <vector>

#include "aircraft_state.hpp"
#include "smc_problem.hpp"

namespace tma {

struct PlanQuality {
  double mean_objective = 0;     ///< J_T (report eq. J_T), mean over the aircraft and the samples
  double feasible_fraction = 0;  ///< samples in which every aircraft met every constraint
  double aircraft_feasible_fraction = 0;  ///< (aircraft, sample) pairs that met every constraint
};

/// Flies `plan` ([n_aircraft * H], as BestParticle::controls) in `samples` realisations of
/// the problem's wind drawn with `seed` (RngPurpose::PlanEvaluation streams).
PlanQuality plan_quality(const SmcProblem& problem, const std::vector<Control>& plan, int samples, std::uint64_t seed);

} // namespace tma
