#include "landing_sequence.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace tma {

const char* sequence_priority_name(SequencePriority p) {
  switch (p) {
    case SequencePriority::None: return "none";
    case SequencePriority::LowFuel: return "low_fuel";
    case SequencePriority::Emergency: return "emergency";
  }
  return "?";
}

real approach_time_s(real distance_m, real gate_m, real far_tas_mps, real gate_tas_mps) {
  if (distance_m <= gate_m) return distance_m / gate_tas_mps;
  return gate_m / gate_tas_mps + (distance_m - gate_m) / far_tas_mps;
}

real approach_distance_m(real time_s, real gate_m, real far_tas_mps, real gate_tas_mps) {
  const real gate_s = gate_m / gate_tas_mps;
  if (time_s <= gate_s) return time_s * gate_tas_mps;
  return gate_m + (time_s - gate_s) * far_tas_mps;
}

real threshold_spacing_s(const SequencingSettings& s, const SequenceCandidate& leader,
                         const SequenceCandidate& follower) {
  const real distance_m = std::fmax(s.radar_minimum_m, wake_separation_m(leader.wake, follower.wake));
  const real time_s = s.spacing_buffer * distance_m / std::fmax(follower.approach_tas_mps, 1.0f);
  return std::fmax(time_s, s.runway_occupancy_s);
}

std::vector<SequenceSlot> LandingSequencer::update(const std::vector<SequenceCandidate>& arrivals, real now_s) {
  std::map<std::string, const SequenceCandidate*> by_id;
  for (const SequenceCandidate& c : arrivals) by_id[c.id] = &c;

  // Each aircraft's place is decided by the estimate it had when it joined (its key), not
  // the one of the moment: one absorbing a delay on a stretched path has a later estimate
  // every update, and by that it would fall back behind each newcomer and fly out further.
  // The key moves earlier when the estimate does (by more than the margin), and later only
  // when the aircraft can no longer make its slot (a missed approach).
  std::map<std::string, Entry> entries;
  for (const SequenceCandidate& c : arrivals) {
    const auto it = entries_.find(c.id);
    Entry e{c.eta_s, c.eta_s};
    if (it != entries_.end()) {
      e = it->second;
      if (c.eta_s < e.key_s - settings_.resequence_margin_s) e.key_s = c.eta_s;
      if (c.eta_s > e.target_s + settings_.missed_slot_s) e.key_s = c.eta_s;
    }
    entries[c.id] = e;
  }

  // The last order, of those still here; then the new ones by their estimates.
  std::vector<const SequenceCandidate*> order;
  for (const std::string& id : order_) {
    const auto it = by_id.find(id);
    if (it != by_id.end()) order.push_back(it->second);
  }
  std::vector<const SequenceCandidate*> fresh;
  for (const SequenceCandidate& c : arrivals) {
    if (!entries_.count(c.id)) fresh.push_back(&c);
  }
  // Equal estimates by id: the order the aircraft come in (a source's, a map's) decides nothing.
  std::sort(fresh.begin(), fresh.end(), [](const SequenceCandidate* a, const SequenceCandidate* b) {
    return a->eta_s != b->eta_s ? a->eta_s < b->eta_s : a->id < b->id;
  });

  const auto key = [&](const SequenceCandidate* c) { return entries.at(c->id).key_s; };
  const auto fixed = [&](const SequenceCandidate* c) {
    return c->committed || c->eta_s - now_s < settings_.freeze_s;
  };
  // b may pass a (the one ahead of it): b is on the final approach course and due before a,
  // which is not (it cannot wait for a); or a is not fixed, and b has the higher priority,
  // or the same and an earlier key.
  const auto passes = [&](const SequenceCandidate* b, const SequenceCandidate* a) {
    if (b->committed && !a->committed && b->eta_s < a->eta_s) return true;
    if (fixed(a) || b->priority < a->priority) return false;
    if (b->priority > a->priority) return true;
    return key(b) < key(a) || (key(b) == key(a) && b->id < a->id);
  };
  for (const SequenceCandidate* c : fresh) order.push_back(c);
  // From the front, each moves up past those it may pass.
  for (std::size_t i = 1; i < order.size(); ++i) {
    for (std::size_t j = i; j > 0 && passes(order[j], order[j - 1]); --j) std::swap(order[j], order[j - 1]);
  }

  std::vector<SequenceSlot> slots;
  order_.clear();
  for (std::size_t k = 0; k < order.size(); ++k) {
    const SequenceCandidate& c = *order[k];
    SequenceSlot s;
    s.id = c.id;
    s.number = static_cast<int>(k) + 1;
    s.eta_s = c.eta_s;
    s.target_s = c.eta_s;
    if (k > 0) s.target_s = std::fmax(c.eta_s, slots.back().target_s + threshold_spacing_s(settings_, *order[k - 1], c));
    s.priority = c.priority;
    s.wake = c.wake;
    slots.push_back(s);
    order_.push_back(c.id);
    entries.at(c.id).target_s = s.target_s;
  }
  entries_ = std::move(entries);
  return slots;
}

}  // namespace tma
