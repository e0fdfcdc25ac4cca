#include "traffic_picture.hpp"

#include <algorithm>
#include <sstream>

#include "log_text.hpp"

namespace tma::service {

namespace {

SourceClock::Settings clock_settings(const PictureSettings& p) {
  SourceClock::Settings c;
  c.rate = p.rate;
  c.future_after_s = p.future_after_s;
  c.stale_after_s = p.stale_after_s;
  c.live_for = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(p.stale_after_s / p.rate));
  return c;
}

}  // namespace

TrafficPicture::TrafficPicture(PictureSettings settings, TypeResolver resolve, RejectionLog on_rejection,
                               SurrogateLog on_surrogate, SourceLog on_source_over_limit)
    : settings_(settings), resolve_(std::move(resolve)), on_rejection_(std::move(on_rejection)),
      on_surrogate_(std::move(on_surrogate)), on_source_over_limit_(std::move(on_source_over_limit)),
      clock_(clock_settings(settings)), book_(settings.sources, settings.rate) {}

std::chrono::nanoseconds TrafficPicture::silence() const {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(settings_.stale_after_s / settings_.rate));
}

std::optional<Rejection> TrafficPicture::check_history(const dds::StateMessage& m, const Track* t) const {
  if (t != nullptr && !t->callsign.empty() && !m.callsign.empty() && m.callsign != t->callsign) {
    // A track id is one airframe; a second callsign on it is a data error (two feeds mixed
    // up), not a new flight: keep the first until the track is dropped.
    return Rejection{RejectReason::CallsignChanged,
                     "callsign '" + log_text(m.callsign) + "', the track has '" + log_text(t->callsign) + "'"};
  }
  if (t != nullptr && m.time_s < t->time_s) {
    std::ostringstream s;
    s << "time " << m.time_s << " s before the previous sample's " << t->time_s << " s";
    return Rejection{RejectReason::TimeBackwards, s.str()};
  }
  return std::nullopt;
}

std::optional<Rejection> TrafficPicture::check_source(const dds::StateMessage& m, const Track* t, SteadyTime at) {
  if (t != nullptr && t->source != m.writer) {
    // One airframe, two live feeds: the first keeps it (a second must not steer the
    // advisories of an aircraft it did not bring). A silent owner hands it over.
    if (!book_.silent_for(t->source, at, silence())) {
      return Rejection{RejectReason::OtherSource, "the id is held by source " + log_text(t->source)};
    }
    return std::nullopt;
  }
  if (t != nullptr) return std::nullopt;
  bool newly_over = false;
  std::optional<std::string> why = book_.admit_new_id(m.writer, at, &newly_over);
  if (!why) return std::nullopt;
  if (newly_over && on_source_over_limit_) on_source_over_limit_(m.writer, *why);
  return Rejection{RejectReason::SourceLimit, *why};
}

std::optional<Rejection> TrafficPicture::check_clock(const dds::StateMessage& m, SteadyTime at) {
  // Only trusted sources vote on the clock: many sources on probation or over a limit, each
  // a little behind, must not drag the reference until the real traffic looks 'future'.
  // (A source's first sample, before the book knows it, votes: the first source sets the clock.)
  const bool trusted = !book_.over_limit(m.writer) && !(book_.knows(m.writer) && book_.on_probation(m.writer, at));
  const SourceClock::Verdict v = clock_.observe(m.writer, m.time_s, at, trusted);
  if (v == SourceClock::Verdict::Ok) return std::nullopt;
  const std::optional<double> now = clock_.now_s(at);
  std::ostringstream s;
  s << "time " << m.time_s << " s is more than "
    << (v == SourceClock::Verdict::Future ? settings_.future_after_s : settings_.stale_after_s) << " s "
    << (v == SourceClock::Verdict::Future ? "ahead of" : "behind") << " the service's clock (" << now.value_or(0.0)
    << " s)";
  return Rejection{v == SourceClock::Verdict::Future ? RejectReason::Future : RejectReason::Stale, s.str()};
}

void TrafficPicture::reject(const dds::StateMessage& m, const Rejection& r, SteadyTime at) {
  ++rejections_[static_cast<std::size_t>(r.reason)];
  const auto it = tracks_.find(m.id);
  const bool off_clock = r.reason == RejectReason::Stale || r.reason == RejectReason::Future;
  const std::optional<std::string> over = book_.rejected(m.writer, at, r.reason == RejectReason::SourceLimit,
                                                         r.reason == RejectReason::Future, off_clock && it == tracks_.end());
  if (over && on_source_over_limit_) on_source_over_limit_(m.writer, *over);
  if (it != tracks_.end() && it->second.source == m.writer) it->second.rejected_since_taken = true;
  // A source over its limit is logged once (on_source_over_limit), not once per id.
  if (r.reason == RejectReason::SourceLimit || book_.over_limit(m.writer) || !on_rejection_) return;
  if (logged_.size() >= kMaxLogged) {
    if (!log_full_noted_) on_rejection_(m.id, r.reason, "and further rejections: counted, not logged");
    log_full_noted_ = true;
    return;
  }
  if (logged_.insert({m.id, static_cast<int>(r.reason)}).second) on_rejection_(m.id, r.reason, r.detail);
}

TypeInfo TrafficPicture::type_of(const std::string& icao_type) {
  auto it = types_.find(icao_type);
  if (it != types_.end()) return it->second;
  if (types_.size() >= kMaxTypes) return resolve_(icao_type);
  return types_.emplace(icao_type, resolve_(icao_type)).first->second;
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
  if (known == nullptr && book_.over_limit(m.writer)) {
    // The flood's path, first and cheapest: the reader thread must keep up with it, or the
    // well-behaved sources' samples queue behind it.
    ++rejections_[static_cast<std::size_t>(RejectReason::SourceLimit)];
    book_.rejected(m.writer, received_at, true, false, false);
    return RejectReason::SourceLimit;
  }
  std::optional<Rejection> r = check_sample_values(m, settings_.limits);
  std::optional<TypeInfo> type;
  if (!r && (known == nullptr || known->icao_type != m.icao_type)) type = type_of(m.icao_type);
  if (!r) r = check_plausibility(m, type ? type->cruise_mach : known->type.cruise_mach, settings_.plausibility);
  if (!r) r = check_history(m, known);
  if (!r) r = check_clock(m, received_at);
  if (!r) r = check_source(m, known, received_at);
  if (r) {
    reject(m, *r, received_at);
    const bool history = r->reason == RejectReason::TimeBackwards || r->reason == RejectReason::Stale;
    if (settings_.hold_for_restart && history && (held_.size() < kMaxHeld || held_.count(m.id) != 0)) {
      held_[m.id] = Held{m, received_at};
    }
    return r->reason;
  }
  held_.erase(m.id);  // a newer sample of the aircraft was accepted
  book_.accepted(m.writer, received_at);
  Track& t = tracks_[m.id];
  if (known == nullptr) {
    t.id = m.id;
    t.order = next_order_++;
    t.source = m.writer;
    book_.held(m.writer, +1);
  } else if (t.source != m.writer) {  // handed over by a silent source
    book_.held(t.source, -1);
    book_.held(m.writer, +1);
    t.source = m.writer;
  }
  if (t.callsign.empty()) t.callsign = m.callsign;  // the first non-empty callsign, once
  if (type) {
    t.icao_type = m.icao_type;
    t.type = *type;
    if (t.type.surrogate && on_surrogate_) on_surrogate_(m.id, m.icao_type, t.type);
  }
  t.role = m.role;
  if (known == nullptr || m.time_s > t.time_s) ++t.samples;
  t.time_s = m.time_s;
  t.state = m.state;
  t.intent = m.intent;
  t.emergency = m.emergency;
  t.received_at = received_at;
  return std::nullopt;
}

void TrafficPicture::erase_track(std::map<std::string, Track>::iterator it) {
  book_.held(it->second.source, -1);
  tracks_.erase(it);
}

void TrafficPicture::set_frame_time(double time_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  clock_.set_frame_time(time_s);
}

std::optional<double> TrafficPicture::clock_now_s(SteadyTime at) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return clock_.now_s(at);
}

RunRestart TrafficPicture::restart_run(const std::vector<std::string>& ids, double time_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::set<std::string> listed(ids.begin(), ids.end());
  RunRestart r;
  clock_.set_frame_time(time_s);
  for (auto it = tracks_.begin(); it != tracks_.end();) {
    if (listed.count(it->first) == 0 || it->second.time_s > time_s) {
      erase_track(it++);
      ++r.dropped;
      continue;
    }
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
  const auto it = tracks_.find(id);
  if (it != tracks_.end()) erase_track(it);
}

std::vector<Track> TrafficPicture::take_active(SteadyTime now, std::chrono::nanoseconds max_silence,
                                               std::chrono::nanoseconds coast) {
  std::lock_guard<std::mutex> lock(mutex_);
  // Per source: tracks heard once, and confirmed ones (Track::unconfirmed).
  std::map<std::string, std::pair<std::uint32_t, std::uint32_t>> once_and_confirmed;
  for (const auto& [id, t] : tracks_) {
    auto& c = once_and_confirmed[t.source];
    ++(t.samples < 2 ? c.first : c.second);
  }
  const std::uint32_t allowance = std::min(settings_.sources.max_aircraft, settings_.sources.burst_ids) / 2;
  std::vector<Track> out;
  for (auto it = tracks_.begin(); it != tracks_.end();) {
    const auto silence = now - it->second.received_at;
    // Forgotten after a long silence, so a day's traffic does not accumulate.
    if (silence > 20 * max_silence) {
      erase_track(it++);
      continue;
    }
    const Track& t = it->second;
    const bool over = book_.over_limit(t.source), probation = book_.on_probation(t.source, now);
    const bool coasts = silence > max_silence && silence <= coast && t.samples >= 2 && !over && !probation;
    if (silence <= max_silence || coasts) {
      out.push_back(t);
      out.back().source_over_limit = over;
      out.back().source_on_probation = probation;
      const auto& c = once_and_confirmed[t.source];
      out.back().unconfirmed = t.samples < 2 && c.first > c.second + allowance;
      out.back().coasting = coasts;
      it->second.rejected_since_taken = false;
    }
    ++it;
  }
  clock_.forget_silent(now, 20 * max_silence);
  book_.forget_silent(now, 20 * max_silence);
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
    out.back().source_over_limit = book_.over_limit(it->second.source);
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

std::vector<SourceStats> TrafficPicture::source_stats(SteadyTime now) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return book_.stats(now);
}

std::uint32_t TrafficPicture::sources_over_limit() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return book_.over_limit_sources();
}

}  // namespace tma::service
