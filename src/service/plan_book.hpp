#pragma once
/// @file plan_book.hpp
/// @brief The last solved plan of each aircraft, for fallbacks: at update k a plan solved at
/// update j is shifted k - j steps (the last control repeated), as the controller's own warm
/// start does; after H updates it has nothing left and the fallback becomes "hold". Kept by
/// the update loop itself, so a fallback never has to touch the controller while a late
/// solve may still be running on it.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/aircraft_state.hpp"

namespace tma::service {

class PlanBook {
 public:
  /// The plan solved for `id` at `update` from its state at `valid_from_s` (source time).
  void record(const std::string& id, std::uint32_t update, double valid_from_s, std::vector<Control> controls);

  /// The plan of `id` shifted to `update` (H controls), or none when there is none or it is
  /// used up.
  std::optional<std::vector<Control>> shifted(const std::string& id, std::uint32_t update) const;

  /// The controls `id` flies from source time `time_s` on, steps of `dt_s` (H controls,
  /// the last repeated): what an aircraft that follows its advice flies while it is not
  /// heard (common_instant.hpp). None when there is no plan, or it starts after `time_s`
  /// or is used up by then.
  std::optional<std::vector<Control>> flown_from(const std::string& id, double time_s, double dt_s) const;

  /// Forgets aircraft that are not in `ids` (landed, exited, lost).
  void keep_only(const std::vector<std::string>& ids);

  /// Forgets every plan (a new run of a lockstep source).
  void clear() { plans_.clear(); }

 private:
  struct Entry {
    std::uint32_t update = 0;
    double valid_from_s = 0;
    std::vector<Control> controls;
  };
  std::map<std::string, Entry> plans_;
};

} // namespace tma::service
