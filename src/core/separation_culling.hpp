#pragma once
/// @file separation_culling.hpp
/// @brief The pairs of one update that no rollout can bring within the separation minima
/// inside the horizon, so that the rollouts skip their checks (issue 21 item 3). Exact: a
/// culled pair is separated at every predicted step of every sample, so plans and weights
/// are bit for bit those of checking every pair (tests/core, SeparationCulling).
///
/// Why the bounds hold, for an aircraft still checked at predicted step k (rollout.hpp
/// checks_separation: not landed and never out of its envelope):
/// - its airspeed at every earlier step was inside its state envelope, at most
///   task_state_envelope's tas_max (which holds the initial airspeed) plus the envelope's
///   0.05 m/s tolerance, and 250 kt while it stays below the low-altitude ceiling;
/// - every control so far was inside its task envelope, so each step climbed or descended
///   at most dt v sin(gamma) within [climb_min, climb_max];
/// - the wind is the nominal (a convex interpolation of its table entries) plus the error,
///   a convex interpolation of node values that the AR(1) recursion W(k+1) = a W(k) + Q v
///   builds from normals no larger than the generators can draw (Box-Muller from 24- or
///   32-bit uniforms: at most 6.66).
/// So its horizontal distance from where it starts grows by at most dt (v_max + w_max) a
/// step, and its height stays inside an interval that widens by the climb and descent reach.
#include <cstdint>

#include "smc_problem.hpp"

namespace tma {

/// Largest standard normal either disturbance generator can return: Box-Muller's radius
/// sqrt(-2 ln u) at the smallest uniform, 2^-25 for the Philox streams (philox.hpp
/// uniform_from_bits) and 2^-32 for cuRAND's XORWOW, 6.66, rounded up with room for
/// fast-math logarithms.
constexpr double kLargestNormal = 6.7;

/// Largest wind speed (m/s) any sample can meet anywhere over `horizon` steps: the largest
/// nominal entry plus the largest error a node can reach (both components together).
double wind_speed_bound_mps(const WindModel& m, int horizon);

/// Where one aircraft can be over the horizon, as seen by the separation checks.
struct SeparationReach {
  double horizontal_m = 0;  ///< largest distance from its initial position
  double z_low_m = 0;       ///< lowest height
  double z_high_m = 0;      ///< highest height
};

SeparationReach separation_reach_of(const ProblemView& pv, int i, double wind_bound_mps);

/// Whether two aircraft can come within the planning minima inside the horizon.
bool may_lose_separation(const ProblemView& pv, int i, int j, const SeparationReach& ri, const SeparationReach& rj);

/// Sets every task's separation_partners: all aircraft when culling is off
/// (SeparationMinima::cull_distant_pairs), else those it may lose separation with.
/// Returns the number of pairs culled.
int cull_separation_pairs(SmcProblem& problem);

} // namespace tma
