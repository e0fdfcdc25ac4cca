#include "plan_book.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace tma::service {

namespace {

/// `c` moved `steps` steps on, the last control repeated; none when used up.
std::optional<std::vector<Control>> moved_on(const std::vector<Control>& c, std::size_t steps) {
  const std::size_t h = c.size();
  if (steps >= h) return std::nullopt;
  std::vector<Control> out(h);
  for (std::size_t k = 0; k < h; ++k) out[k] = c[std::min(k + steps, h - 1)];
  return out;
}

}  // namespace

void PlanBook::record(const std::string& id, std::uint32_t update, double valid_from_s, std::vector<Control> controls) {
  plans_[id] = Entry{update, valid_from_s, std::move(controls)};
}

std::optional<std::vector<Control>> PlanBook::shifted(const std::string& id, std::uint32_t update) const {
  const auto it = plans_.find(id);
  if (it == plans_.end() || it->second.controls.empty() || update < it->second.update) return std::nullopt;
  return moved_on(it->second.controls, update - it->second.update);
}

std::optional<std::vector<Control>> PlanBook::flown_from(const std::string& id, double time_s, double dt_s) const {
  const auto it = plans_.find(id);
  if (it == plans_.end() || it->second.controls.empty() || !(dt_s > 0.0)) return std::nullopt;
  // Half a step of slack: sample times carry the source's rounding.
  const double steps = std::floor((time_s - it->second.valid_from_s) / dt_s + 0.5);
  if (steps < 0.0) return std::nullopt;
  return moved_on(it->second.controls, static_cast<std::size_t>(steps));
}

void PlanBook::keep_only(const std::vector<std::string>& ids) {
  const std::set<std::string> keep(ids.begin(), ids.end());
  for (auto it = plans_.begin(); it != plans_.end();) {
    it = keep.count(it->first) != 0 ? std::next(it) : plans_.erase(it);
  }
}

} // namespace tma::service
