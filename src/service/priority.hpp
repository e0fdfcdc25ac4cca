#pragma once
/// @file priority.hpp
/// @brief Which aircraft the optimiser takes when it cannot take everyone (issue 22): the
/// problem holds at most kMaxAircraft. Aircraft near each other (a conflict to resolve) and
/// near the runway (the least time to act) first: the score is the distance to the arrival
/// runway's threshold plus the distance to the nearest other aircraft (capped at
/// kNeighbourCap_m, so an aircraft alone is ranked by its runway distance), smallest first;
/// ties keep first-seen order. The rest get hold advisories, counted in the status.
#include <cstddef>
#include <vector>

#include "core/aircraft_state.hpp"

namespace tma::service {

/// Nearest-neighbour distances beyond this do not matter (three times the TMA's usual
/// 10 NM spacing on final).
constexpr double kNeighbourCap_m = 50000.0;

/// Indices into `states` of the `capacity` aircraft to solve, in ascending index order (the
/// input order is first-seen order, which a lockstep run reproduces); all of them when they
/// fit.
std::vector<std::size_t> choose_for_optimiser(const std::vector<AircraftState>& states, std::size_t capacity,
                                              double runway_x_m, double runway_y_m);

}  // namespace tma::service
