#pragma once
/// @file separation_partners.hpp
/// @brief Which pairs a rollout checks for separation (issue 21 item 3): each task's
/// AircraftTask::separation_partners, as the rollouts read it on both backends. The host
/// side that fills it is separation_culling.hpp.
#include <cstdint>

#include "hd.hpp"
#include "problem.hpp"

namespace tma {

/// Whether a rollout checks the pair (i, j): both tasks list each other (the culling is
/// symmetric; a hand-made problem that never culled lists everyone).
TMA_HD inline bool checks_pair(const ProblemView& pv, int i, int j) {
  return ((pv.tasks[i].separation_partners >> j) & 1u) != 0u;
}

/// The partners of aircraft i among i + 1 .. i + reach (mod n) as offsets: bit d - 1 set
/// when i checks i + d. The GPU's rollout kernel checks aircraft i against exactly these
/// (rollout_kernel.cuh separation_reach), so it walks the set bits instead of every d.
TMA_HD inline std::uint64_t partner_offsets(const ProblemView& pv, int i, int reach) {
  const int n = pv.n_aircraft;
  std::uint64_t offsets = 0u;
  for (int d = 1; d <= reach; ++d) {
    const int j = i + d < n ? i + d : i + d - n;
    if (checks_pair(pv, i, j)) offsets |= std::uint64_t{1} << (d - 1);
  }
  return offsets;
}

} // namespace tma
