#pragma once
/// @file source_clock.hpp
/// @brief The service's own notion of source time (issue 22): what time a sample should carry
/// now, so that a sample is judged against the service's clock, not against the newest
/// sample seen. A sample far ahead of it is `future`, far behind it `stale`; neither ever
/// moves the clock.
///
/// Real time. Sources do not share an epoch (tma-replay sends the recorded UTC time,
/// tma-plant counts from 0, both K times faster at --rate K), so the offset between source
/// time and the service's steady clock (scaled by K) is learnt from the samples:
/// - per source (DDS writer), its offset is the median of the offsets of its last
///   kOffsetWindow samples, so one wild sample (time 1e12 s) does not move it;
/// - the reference offset is the median of the offsets of the sources that agree with it
///   (within `future_after_s`), so it follows their common drift;
/// - while any agreeing source is live, a source with another clock (one hour ahead, or
///   jumping) cannot take the reference over: its samples are judged against it;
/// - when no agreeing source is live (the first sample ever, or every source that set the
///   reference has gone silent, e.g. a replay started again), the largest group of live,
///   trusted sources that agree with each other sets it; ties go to the source heard first.
/// Limitation: a source that is the first ever heard sets the reference; sources that come
/// later with another clock are judged against it while it stays live.
///
/// Lockstep. The reference is the newest frame time (the frame source paces the run).
#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>

namespace tma::service {

class SourceClock {
 public:
  using Time = std::chrono::steady_clock::time_point;
  enum class Verdict { Ok, Future, Stale };

  struct Settings {
    double rate = 1.0;            ///< K: source seconds per wall second
    double future_after_s = 20.0; ///< a sample more than this ahead of the clock is future
    double stale_after_s = 20.0;  ///< a sample more than this behind the clock is stale
    std::chrono::nanoseconds live_for{std::chrono::seconds(1)};  ///< a source silent longer is not live
  };

  /// Samples per source whose offsets are kept (the median of them is the source's offset).
  static constexpr std::size_t kOffsetWindow = 15;

  explicit SourceClock(Settings s);

  /// Real time: judges one sample's time from `source` (received `at`) against the
  /// reference as it stands, then learns from it (every sample with valid values is learnt
  /// from, so a source whose clock really jumped is followed after half a window).
  /// `trusted`: the source is within its limits (only trusted sources may set the reference).
  Verdict observe(const std::string& source, double time_s, Time at, bool trusted);

  /// Lockstep: the newest frame's time becomes the reference (a new run may go back).
  void set_frame_time(double time_s);
  bool lockstep() const { return frame_time_s_.has_value(); }

  /// The source time the service expects at `at`; none before the first sample (or frame).
  std::optional<double> now_s(Time at) const;

  /// Forgets sources silent for longer than `older_than` (memory stays bounded).
  void forget_silent(Time now, std::chrono::nanoseconds older_than);
  std::size_t sources() const { return sources_.size(); }

 private:
  struct Source {
    std::deque<double> offsets_s;  ///< newest last
    double offset_s = 0;           ///< median of offsets_s
    Time last_heard;
    std::uint64_t first_heard = 0; ///< order of first sample
    bool trusted = true;
  };

  double scaled_s(Time at) const;
  bool live(const Source& s, Time now) const;
  void update_reference(Time now);

  Settings settings_;
  Time epoch_;
  std::map<std::string, Source> sources_;
  std::uint64_t next_order_ = 0;
  std::optional<double> reference_offset_s_;  ///< source time - scaled steady time
  std::optional<double> frame_time_s_;        ///< lockstep
};

}  // namespace tma::service
