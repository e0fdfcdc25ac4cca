#include "plan_book.hpp"

#include <algorithm>
#include <set>

namespace tma::service {

void PlanBook::record(const std::string& id, std::uint32_t update, std::vector<Control> controls) {
  plans_[id] = Entry{update, std::move(controls)};
}

std::optional<std::vector<Control>> PlanBook::shifted(const std::string& id, std::uint32_t update) const {
  const auto it = plans_.find(id);
  if (it == plans_.end() || it->second.controls.empty() || update < it->second.update) return std::nullopt;
  const std::vector<Control>& c = it->second.controls;
  const std::size_t h = c.size();
  const std::size_t steps = update - it->second.update;
  if (steps >= h) return std::nullopt;
  std::vector<Control> out(h);
  for (std::size_t k = 0; k < h; ++k) out[k] = c[std::min(k + steps, h - 1)];
  return out;
}

void PlanBook::keep_only(const std::vector<std::string>& ids) {
  const std::set<std::string> keep(ids.begin(), ids.end());
  for (auto it = plans_.begin(); it != plans_.end();) {
    it = keep.count(it->first) != 0 ? std::next(it) : plans_.erase(it);
  }
}

} // namespace tma::service
