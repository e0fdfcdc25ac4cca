#include "traffic_picture.hpp"

#include <algorithm>
#include <sstream>

namespace tma::service {

TrafficPicture::TrafficPicture(PictureSettings settings, TypeResolver resolve, RejectionLog on_rejection,
                               SurrogateLog on_surrogate)
    : settings_(settings), resolve_(std::move(resolve)), on_rejection_(std::move(on_rejection)),
      on_surrogate_(std::move(on_surrogate)) {}

std::optional<Rejection> TrafficPicture::check_history(const dds::StateMessage& m, const Track* t) const {
  if (t != nullptr && !t->callsign.empty() && m.callsign != t->callsign) {
    // A track id is one airframe; a second callsign on it is a data error (two feeds mixed
    // up), not a new flight: keep the first until the track is dropped.
    return Rejection{RejectReason::CallsignChanged, "callsign '" + m.callsign + "', the track has '" + t->callsign + "'"};
  }
  if (t != nullptr && m.time_s < t->time_s) {
    std::ostringstream s;
    s << "time " << m.time_s << " s before the previous sample's " << t->time_s << " s";
    return Rejection{RejectReason::TimeBackwards, s.str()};
  }
  if (newest_time_s_ && m.time_s < *newest_time_s_ - settings_.stale_after_s) {
    std::ostringstream s;
    s << "time " << m.time_s << " s is more than " << settings_.stale_after_s << " s older than the picture's "
      << *newest_time_s_ << " s";
    return Rejection{RejectReason::Stale, s.str()};
  }
  return std::nullopt;
}

void TrafficPicture::reject(const std::string& id, const Rejection& r) {
  ++rejections_[static_cast<std::size_t>(r.reason)];
  const auto it = tracks_.find(id);
  if (it != tracks_.end()) it->second.rejected_since_taken = true;
  if (logged_.insert({id, static_cast<int>(r.reason)}).second && on_rejection_) on_rejection_(id, r.reason, r.detail);
}

std::optional<RejectReason> TrafficPicture::offer(const dds::StateMessage& m, SteadyTime received_at) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::optional<RejectReason> r = offer_locked(m, received_at);
  if (!r) accepted_.notify_all();
  return r;
}

std::optional<RejectReason> TrafficPicture::offer_locked(const dds::StateMessage& m, SteadyTime received_at) {
  const auto it = tracks_.find(m.id);
  const Track* known = it == tracks_.end() ? nullptr : &it->second;
  std::optional<Rejection> r = check_sample_values(m, settings_.limits);
  if (!r) r = check_history(m, known);
  if (r) {
    reject(m.id, *r);
    const bool history = r->reason == RejectReason::TimeBackwards || r->reason == RejectReason::Stale;
    if (settings_.hold_for_restart && history) held_[m.id] = Held{m, received_at};
    return r->reason;
  }
  held_.erase(m.id);  // a newer sample of the aircraft was accepted
  Track& t = tracks_[m.id];
  if (known == nullptr) {
    t.id = m.id;
    t.callsign = m.callsign;
    t.order = next_order_++;
  }
  if (known == nullptr || t.icao_type != m.icao_type) {
    auto type = types_.find(m.icao_type);
    if (type == types_.end()) type = types_.emplace(m.icao_type, resolve_(m.icao_type)).first;
    t.icao_type = m.icao_type;
    t.type = type->second;
    if (t.type.surrogate && on_surrogate_) on_surrogate_(m.id, m.icao_type, t.type);
  }
  t.role = m.role;
  t.time_s = m.time_s;
  t.state = m.state;
  t.intent = m.intent;
  t.received_at = received_at;
  newest_time_s_ = std::max(newest_time_s_.value_or(m.time_s), m.time_s);
  return std::nullopt;
}

RunRestart TrafficPicture::restart_run(const std::vector<std::string>& ids, double time_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::set<std::string> listed(ids.begin(), ids.end());
  RunRestart r;
  newest_time_s_.reset();
  for (auto it = tracks_.begin(); it != tracks_.end();) {
    if (listed.count(it->first) == 0 || it->second.time_s > time_s) {
      it = tracks_.erase(it);
      ++r.dropped;
      continue;
    }
    newest_time_s_ = std::max(newest_time_s_.value_or(it->second.time_s), it->second.time_s);
    ++it;
  }
  std::map<std::string, Held> held;
  held.swap(held_);
  for (const auto& [id, h] : held) {
    if (listed.count(id) != 0 && !offer_locked(h.message, h.received_at)) ++r.admitted;
  }
  if (r.admitted > 0) accepted_.notify_all();
  return r;
}

void TrafficPicture::remove(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  tracks_.erase(id);
  forget_time_if_empty();
}

void TrafficPicture::forget_time_if_empty() {
  if (tracks_.empty()) newest_time_s_.reset();
}

std::vector<Track> TrafficPicture::take_active(SteadyTime now, std::chrono::nanoseconds max_silence) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<Track> out;
  for (auto it = tracks_.begin(); it != tracks_.end();) {
    const auto silence = now - it->second.received_at;
    // Forgotten after a long silence, so a day's traffic does not accumulate.
    if (silence > 20 * max_silence) {
      it = tracks_.erase(it);
      continue;
    }
    if (silence <= max_silence) {
      out.push_back(it->second);
      it->second.rejected_since_taken = false;
    }
    ++it;
  }
  forget_time_if_empty();
  std::sort(out.begin(), out.end(), [](const Track& a, const Track& b) { return a.order < b.order; });
  return out;
}

std::vector<Track> TrafficPicture::take_frame(const std::vector<std::string>& ids, double time_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<Track> out;
  for (const std::string& id : ids) {
    const auto it = tracks_.find(id);
    if (it == tracks_.end() || it->second.time_s != time_s) continue;
    out.push_back(it->second);
    it->second.rejected_since_taken = false;
  }
  return out;
}

bool TrafficPicture::frame_complete(const std::vector<std::string>& ids, double time_s) const {
  return std::all_of(ids.begin(), ids.end(), [&](const std::string& id) {
    const auto it = tracks_.find(id);
    return it != tracks_.end() && it->second.time_s == time_s;
  });
}

bool TrafficPicture::wait_for_frame(const std::vector<std::string>& ids, double time_s, SteadyTime until) {
  std::unique_lock<std::mutex> lock(mutex_);
  return accepted_.wait_until(lock, until, [&] { return frame_complete(ids, time_s); });
}

bool TrafficPicture::wait_for_any(SteadyTime until) {
  std::unique_lock<std::mutex> lock(mutex_);
  return accepted_.wait_until(lock, until, [&] { return !tracks_.empty(); });
}

std::array<std::uint32_t, kRejectReasons> TrafficPicture::rejections() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return rejections_;
}

std::size_t TrafficPicture::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return tracks_.size();
}

} // namespace tma::service
