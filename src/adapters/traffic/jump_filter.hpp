#pragma once
/// @file jump_filter.hpp
/// @brief Rejects values out of range, and points no aircraft could have flown to: jumps
/// in position or altitude faster than the limits of CleaningSettings.
#include "cleaning_settings.hpp"
#include "rejection_log.hpp"
#include "track.hpp"

namespace tma::traffic {

/// Needs localised points in time order without duplicates. Each rejection is counted per
/// reason.
///
/// An altitude or ground speed out of range (AltitudeOutOfRange, GroundSpeedOutOfRange) loses
/// that value, which cleaning then fills or derives from the neighbours: the Heathrow file has
/// hundreds of negative ground speeds on good positions.
///
/// A jump is only evidence that one of two points is wrong, not which. So the points kept are
/// the longest chain in which each point is reachable from the one before it within the speed
/// and climb limits, a point linking back at most `link_window` points; the others are
/// rejected (HorizontalJump, VerticalJump, by the limit broken from the nearest kept point).
/// A spike, a bad first fix and a run of time-compressed fixes all fall out of the chain; a
/// lasting offset costs only the points before it becomes reachable.
void reject_implausible_points(Track& track, const CleaningSettings& settings, RejectionLog& log);

} // namespace tma::traffic
