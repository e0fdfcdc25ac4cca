#pragma once
/// @file conflict_pairs.hpp
/// @brief Which pairs of a frame are predicted to lose separation (SPEC C7: closer than
/// 3 NM laterally and 1,000 ft vertically at the same predicted instant), so the display
/// can draw a line between them. The service only flags each aircraft; the display needs
/// the pair.
#include <vector>

#include "core/model_settings.hpp"
#include "display_frame.hpp"

namespace tma::display {

/// Predicted points of two tracks count as the same instant when their times are within
/// this (both tracks step on the same update interval; half a second covers rounding).
constexpr double kSameInstantS = 0.5;

/// The pairs, each once (a before b in frame order), at their first predicted loss.
std::vector<ConflictPair> find_conflicts(const std::vector<DisplayAircraft>& aircraft, const SeparationMinima& minima);

/// A state flown straight on at its TAS and vertical rate: `steps` points `step_s` apart
/// after `time_s` (what the display predicts for an aircraft without an advisory).
std::vector<PredictedPoint> dead_reckon(const AircraftState& s, double vertical_rate_mps, double time_s, double step_s,
                                        int steps);

} // namespace tma::display
