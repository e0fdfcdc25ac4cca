#pragma once
/// @file passage_window.hpp
/// @brief Which TMA passages a time window selects: the flights that entered in it (what
/// tma-tracks lists by default) or the flights in the TMA at some time in it (what a replay of
/// the window publishes).
#include <optional>

#include "tma_clip.hpp"

namespace tma::traffic {

/// UTC seconds since 1970; an unset bound is open.
struct TimeWindow {
  std::optional<double> from_s;  ///< inclusive
  std::optional<double> to_s;    ///< exclusive
};

enum class WindowSelect {
  Entered,  ///< entry time in [from, to)
  Active,   ///< in the TMA at some time in [from, to): exit >= from and entry < to
};

bool in_window(const TmaPassage& passage, const TimeWindow& window, WindowSelect select);

} // namespace tma::traffic
