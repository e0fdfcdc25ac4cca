#pragma once
/// @file traffic_picture.hpp
/// @brief The latest valid state of every aircraft (issue 5, ARCHITECTURE decision 7).
/// Samples arrive on the DDS reader's thread and are validated here: bad values, values
/// implausible for an aircraft, time going backwards, samples behind (stale) or ahead
/// (future) of the service's clock (source_clock.hpp), an id that changes callsign or is
/// held by another live source, and new ids of a source over its limits (source_book.hpp)
/// are rejected and counted per reason and per source, and logged once per aircraft and
/// reason (once per source for its limits; ids escaped); an unknown type gets a flagged
/// surrogate. The update loop takes the active aircraft from its own thread.
///
/// Callsigns: a track keeps the first non-empty callsign it is given. A track first seen
/// without one (a feed that has not yet decoded the identification) takes the first it gets,
/// once; a different one after that is rejected. An empty callsign later is accepted (not
/// transmitted), and the track keeps its callsign.
#include <array>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "adapters/dds/messages.hpp"
#include "aircraft_types.hpp"
#include "plausibility.hpp"
#include "sample_validation.hpp"
#include "source_book.hpp"
#include "source_clock.hpp"

namespace tma::service {

using SteadyClock = std::chrono::steady_clock;
using SteadyTime = SteadyClock::time_point;

struct PictureSettings {
  /// A sample behind the service's clock by more than this (source seconds) is stale; an
  /// aircraft not heard from for this long (wall time, scaled by 1/K) leaves the active set.
  double stale_after_s = 20.0;
  /// A confirmed track of a trusted source silent for longer than stale_after_s is still
  /// planned, from its last state flown on (Track::coasting), until it has been silent this
  /// long (source seconds; not below stale_after_s).
  double coast_s = 40.0;
  /// A sample ahead of the service's clock by more than this (source seconds) is future.
  double future_after_s = 20.0;
  /// K, source seconds per wall second (the service's clock rate).
  double rate = 1.0;
  SampleLimits limits;
  PlausibilityLimits plausibility;
  SourceLimits sources;
  /// Lockstep: a sample rejected as going back in time or stale is also held (the newest
  /// per aircraft), so that restart_run can admit it when it turns out to be a new run's.
  bool hold_for_restart = false;
};

/// What restart_run did.
struct RunRestart {
  std::size_t dropped = 0;   ///< tracks of the previous run that left the picture
  std::size_t admitted = 0;  ///< held samples accepted
};

/// What the picture keeps of one aircraft.
struct Track {
  std::string id;
  std::string source;  ///< the DDS writer it came from (empty: not known)
  std::string callsign;
  std::string icao_type;
  Role role = Role::Arrival;
  double time_s = 0;
  AircraftState state;
  dds::FlightIntent intent;
  bool emergency = false;           ///< declared in the latest sample
  TypeInfo type;
  std::uint64_t order = 0;          ///< first-seen order: the controller's input order
  SteadyTime received_at;
  bool rejected_since_taken = false; ///< a sample was rejected since the last update took it
  bool source_over_limit = false;    ///< set by take_active/take_frame: its source is over a limit
  bool source_on_probation = false;  ///< set by take_active: its source joined late and is on probation
  /// Samples that moved the track on in time: a real feed updates each aircraft every
  /// cycle, a flood of ids sends each id once.
  std::uint32_t samples = 0;
  /// Set by take_active: heard once only, from a source whose once-heard tracks outnumber
  /// its confirmed ones (two samples or more) by more than half its burst. A flood spread
  /// thin over many sources stays within each one's rate and, after a stall of the reader,
  /// out of probation; its ids are never heard twice. Not advised until a second sample
  /// confirms it; a real feed's new aircraft (a few at a time, beside many confirmed ones)
  /// are advised at once.
  bool unconfirmed = false;
  /// Set by take_active: not heard for longer than the staleness limit, but a confirmed
  /// track of a trusted source, within PictureSettings::coast_s. The service plans it from
  /// its last state flown on, as a surveillance tracker coasts a track through missed
  /// plots: a states reader starved for a second by a flood (issue 22; seen on a 2-core CI
  /// machine: every real aircraft unadvised for two updates) must not leave real aircraft
  /// without advice while their feed is fine.
  bool coasting = false;
};

class TrafficPicture {
 public:
  using TypeResolver = std::function<TypeInfo(const std::string& icao_type)>;
  /// Called (under the picture's lock: keep it short) the first time an aircraft has a
  /// sample rejected for a reason, and the first time it is seen on a surrogate type.
  using RejectionLog = std::function<void(const std::string& id, RejectReason, const std::string& detail)>;
  using SurrogateLog = std::function<void(const std::string& id, const std::string& icao_type, const TypeInfo&)>;
  /// Called (under the lock) the first time a source goes over a limit.
  using SourceLog = std::function<void(const std::string& source, const std::string& why)>;

  TrafficPicture(PictureSettings settings, TypeResolver resolve, RejectionLog on_rejection = {},
                 SurrogateLog on_surrogate = {}, SourceLog on_source_over_limit = {});

  /// Validates and keeps a sample (m.writer: its source); returns the reason when it is
  /// rejected. Thread-safe.
  std::optional<RejectReason> offer(const dds::StateMessage& m, SteadyTime received_at);

  /// The source says the aircraft is gone (DDS disposal): it leaves the picture at once.
  void remove(const std::string& id);

  /// Lockstep: the time of the frame being advised; samples are judged against it.
  void set_frame_time(double time_s);
  /// The service's clock in source time at `at` (none before the first sample or frame).
  std::optional<double> clock_now_s(SteadyTime at) const;

  /// Aircraft heard within `max_silence` of `now`, in first-seen order; clears their
  /// rejected-since flags. Aircraft silent for much longer are forgotten. Confirmed tracks
  /// (two samples or more) of a source within its limits and off probation that have been
  /// silent longer, but not longer than `coast`, are taken too, marked Track::coasting.
  std::vector<Track> take_active(SteadyTime now, std::chrono::nanoseconds max_silence,
                                 std::chrono::nanoseconds coast = std::chrono::nanoseconds::zero());

  /// Lockstep: the tracks of `ids` in that order, each with a sample at `time_s` (tracks
  /// missing or at another time are left out). Clears their rejected-since flags.
  std::vector<Track> take_frame(const std::vector<std::string>& ids, double time_s);

  /// Lockstep, at the first frame of a new run of the source (`ids` at `time_s`): the
  /// previous run's tracks leave the picture (those not listed and those ahead of `time_s`:
  /// a source killed before it disposed of its aircraft leaves them behind), the frame time
  /// becomes `time_s`, then the held
  /// samples of the listed aircraft (PictureSettings::hold_for_restart: rejected against
  /// those tracks as going back in time or stale) are offered again.
  RunRestart restart_run(const std::vector<std::string>& ids, double time_s);
  /// Waits until every id has a sample at `time_s`, or `until`; returns whether all did.
  bool wait_for_frame(const std::vector<std::string>& ids, double time_s, SteadyTime until);
  /// Waits until any sample has been accepted, or `until`.
  bool wait_for_any(SteadyTime until);

  /// Rejections since start, indexed by RejectReason.
  std::array<std::uint32_t, kRejectReasons> rejections() const;
  std::size_t size() const;
  std::vector<SourceStats> source_stats(SteadyTime now) const;
  std::uint32_t sources_over_limit() const;

  /// Rejections logged per aircraft at most this many (id, reason) pairs; beyond, they are
  /// counted only (a flood of ids must not grow memory without bound).
  static constexpr std::size_t kMaxLogged = 4096;
  /// Lockstep samples held for restart_run at most.
  static constexpr std::size_t kMaxHeld = 1024;
  /// ICAO types resolved and kept at most (a flood of made-up types is resolved uncached).
  static constexpr std::size_t kMaxTypes = 512;

 private:
  /// offer under the lock (the caller wakes the waiters).
  std::optional<RejectReason> offer_locked(const dds::StateMessage& m, SteadyTime received_at);
  std::optional<Rejection> check_history(const dds::StateMessage& m, const Track* t) const;
  std::optional<Rejection> check_source(const dds::StateMessage& m, const Track* t, SteadyTime at);
  std::optional<Rejection> check_clock(const dds::StateMessage& m, SteadyTime at);
  TypeInfo type_of(const std::string& icao_type);
  void reject(const dds::StateMessage& m, const Rejection& r, SteadyTime at);
  void erase_track(std::map<std::string, Track>::iterator it);
  std::chrono::nanoseconds silence() const;
  bool frame_complete(const std::vector<std::string>& ids, double time_s) const;

  PictureSettings settings_;
  TypeResolver resolve_;
  RejectionLog on_rejection_;
  SurrogateLog on_surrogate_;
  SourceLog on_source_over_limit_;

  mutable std::mutex mutex_;
  std::condition_variable accepted_;
  std::map<std::string, Track> tracks_;
  std::array<std::uint32_t, kRejectReasons> rejections_{};
  std::set<std::pair<std::string, int>> logged_;  ///< (id, reason) already logged
  std::map<std::string, TypeInfo> types_;         ///< resolution per ICAO type
  std::uint64_t next_order_ = 0;
  SourceClock clock_;
  SourceBook book_;
  bool log_full_noted_ = false;
  struct Held {
    dds::StateMessage message;
    SteadyTime received_at;
  };
  std::map<std::string, Held> held_;  ///< hold_for_restart: the last such rejection per aircraft
};

} // namespace tma::service
