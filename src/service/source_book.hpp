#pragma once
/// @file source_book.hpp
/// @brief Per-source accounting of the traffic picture (issue 22): a source is one DDS writer
/// (its GUID, as a plain string from src/adapters/dds).
///
/// Limits. Each source may hold at most `max_aircraft` aircraft and bring new ids at
/// `new_ids_per_s` (source seconds): its whole picture at once when it joins (up to
/// max_aircraft within its first probation_s), then bursts of at most `burst_ids`. The
/// excess is rejected and counted. A source that exceeded a limit once is over its limit
/// from then on, until it leaves (silent, forgotten): its aircraft are not advised and never
/// take the place of aircraft of sources within their limits. Reported in the status and
/// logged once per source.
///
/// Probation. A source first heard later than probation_s / 10 after the first source (the
/// sources the service starts into: a restarted service hears every live writer within
/// that), while another source holds aircraft (a feed restarted after its last run disposed
/// of its aircraft is trusted at once), is on probation for probation_s, and any source is
/// on probation while its recent new ids, and new ids rejected as stale or future, (a count decaying with a time constant of probation_s; for a source heard at
/// start-up, only those after its join) exceed half its burst (burst_ids, at most max_aircraft): its aircraft are heard but not
/// advised. So a flood spread thin over many writers, each within its limits at first, is
/// never trusted between its join and the moment it runs out of ids; a real feed that joins
/// with 13 aircraft is trusted after probation_s, one with 100 after about three times that.
#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace tma::service {

struct SourceLimits {
  /// Aircraft held per source. The busiest TMAs (London, New York) hold about 100 at once;
  /// 200 leaves room for a feed that covers two airports.
  std::uint32_t max_aircraft = 200;
  /// New ids per source second, sustained (after the join). The busiest airports see about
  /// one new aircraft a minute per runway; 0.5 per second (30 a minute) is far above any
  /// real feed of one TMA.
  double new_ids_per_s = 0.5;
  /// New ids at once after a source's first probation_s (a departure bank, a feed's hiccup).
  std::uint32_t burst_ids = 10;
  /// Sources held at once (beyond, a new source's samples are rejected).
  std::uint32_t max_sources = 256;
  /// Source seconds a source joining later is on probation (default: three update intervals).
  double probation_s = 30.0;
};

/// What the status says of one source.
struct SourceStats {
  std::string source;
  std::uint32_t aircraft = 0;       ///< held now
  std::uint32_t accepted = 0;       ///< samples
  std::uint32_t rejected = 0;       ///< samples, any reason
  std::uint32_t over_limit_rejected = 0;  ///< of them, for a limit
  std::uint32_t future = 0;         ///< of them, ahead of the service's clock
  bool over_limit = false;
  bool on_probation = false;
};

class SourceBook {
 public:
  using Time = std::chrono::steady_clock::time_point;

  /// `rate`: K (source seconds per wall second), for the new-id rate.
  SourceBook(SourceLimits limits, double rate);

  /// Whether `source` may bring a new id now; when not, why (and the source is over its
  /// limit from now on). `newly_over` tells the first time.
  std::optional<std::string> admit_new_id(const std::string& source, Time at, bool* newly_over);
  /// Whether a sample of a source not yet known may be taken (the max_sources limit).
  bool knows(const std::string& source) const { return sources_.count(source) != 0; }

  void held(const std::string& source, int delta);
  void accepted(const std::string& source, Time at);
  /// `new_id_off_clock`: a sample of an id not held, rejected as stale or future: it
  /// spends a new id, and a source with none left is over its limit from now on. Returns
  /// why when that made it newly over its limit.
  std::optional<std::string> rejected(const std::string& source, Time at, bool for_limit, bool future, bool new_id_off_clock);
  bool over_limit(const std::string& source) const;
  /// On probation at `now` (see above); a source not known is.
  bool on_probation(const std::string& source, Time now) const;
  bool silent_for(const std::string& source, Time now, std::chrono::nanoseconds d) const;

  /// Forgets sources that hold no aircraft and were silent longer than `older_than`.
  void forget_silent(Time now, std::chrono::nanoseconds older_than);
  std::vector<SourceStats> stats() const;
  std::vector<SourceStats> stats(Time now) const;  ///< with on_probation at `now`
  std::uint32_t over_limit_sources() const;

 private:
  struct Source {
    SourceStats stats;
    double tokens = 0;  ///< new ids it may bring at refilled_at
    Time refilled_at;
    Time last_heard;
    Time first_heard;
    bool trusted_at_join = false;  ///< heard at start-up, or when no other source held aircraft
    double recent_new_ids = 0;  ///< decaying count at recent_at
    Time recent_at;
  };
  Source& source(const std::string& id, Time at);
  std::chrono::nanoseconds probation() const;  ///< in wall time
  /// Its tokens at `at` (refilled at the rate, capped: max_aircraft while joining, then burst_ids).
  double tokens_at(const Source& s, Time at) const;
  double recent_new_ids_at(const Source& s, Time at) const;
  /// A new id brought (admitted, or rejected off the clock): spends a token (it may go
  /// below zero: the caller judges) and, when `toward_probation`, counts for probation.
  void count_new_id(Source& s, Time at, bool toward_probation);
  std::string rate_reason() const;
  bool heard_at_startup(const Source& s) const { return s.trusted_at_join; }

  SourceLimits limits_;
  double rate_;
  std::map<std::string, Source> sources_;
  std::optional<Time> first_heard_;  ///< the first source ever: start of the start-up window
};

}  // namespace tma::service
