#pragma once
/// @file source_book.hpp
/// @brief Per-source accounting of the traffic picture (issue 22): a source is one DDS writer
/// (its GUID, as a plain string from src/adapters/dds). Each source may hold at most
/// `max_aircraft` aircraft and bring new ids at `new_ids_per_s` (source seconds) with a burst
/// of `max_aircraft` (a source's whole picture arrives at once when the service starts); the
/// excess is rejected and counted. A source that exceeded a limit once is over its limit from
/// then on, until it leaves (silent, forgotten): its aircraft are not advised and never take
/// the place of aircraft of sources within their limits. Reported in the status and logged
/// once per source.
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
  /// New ids per source second, sustained (after the burst of max_aircraft). The busiest
  /// airports see one movement a minute per runway; 2 per second is far above any real feed.
  double new_ids_per_s = 2.0;
  /// Sources held at once (beyond, a new source's samples are rejected).
  std::uint32_t max_sources = 256;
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
  void rejected(const std::string& source, Time at, bool for_limit, bool future);
  bool over_limit(const std::string& source) const;
  bool silent_for(const std::string& source, Time now, std::chrono::nanoseconds d) const;

  /// Forgets sources that hold no aircraft and were silent longer than `older_than`.
  void forget_silent(Time now, std::chrono::nanoseconds older_than);
  std::vector<SourceStats> stats() const;
  std::uint32_t over_limit_sources() const;

 private:
  struct Source {
    SourceStats stats;
    double tokens = 0;  ///< new ids it may bring now
    Time refilled_at;
    Time last_heard;
  };
  Source& source(const std::string& id, Time at);

  SourceLimits limits_;
  double rate_;
  std::map<std::string, Source> sources_;
};

}  // namespace tma::service
