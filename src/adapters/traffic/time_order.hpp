#pragma once
/// @file time_order.hpp
/// @brief First cleaning step: points in time order, one point per time.
#include "rejection_log.hpp"
#include "track.hpp"

namespace tma::traffic {

/// Sorts by time (stable, so of several points at one time the first read comes first) and
/// drops every later point with the same time (counted as DuplicateTime). Sources repeat a
/// sample (SWIM approach files give each position twice) and sometimes write out of order.
void sort_and_drop_duplicates(Track& track, RejectionLog& log);

} // namespace tma::traffic
