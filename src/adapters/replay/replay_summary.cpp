#include "replay_summary.hpp"

#include <cstdio>

#include "adapters/traffic/utc_time.hpp"

namespace tma::replay {
namespace {

// printf into a std::string (lines of the summary are short).
template <class... Args>
std::string line(const char* format, Args... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, format, args...);
  return buffer;
}

} // namespace

void count_plan(const ReplayPlan& plan, ReplaySummary& s) {
  s.plan = plan.counts;
  s.flights_planned = plan.flights.size();
  s.arrivals = s.departures = 0;
  for (const ReplayFlight& f : plan.flights) (f.role == Role::Departure ? s.departures : s.arrivals)++;
}

std::string format_summary(const ReplaySummary& s) {
  const PublishCounts& p = s.published;
  const PlanCounts& c = s.plan;
  std::string out;
  out += line("data set: %zu flights read (%zu point records), %zu after cleaning, %zu entered the TMA\n",
              s.flights_read, s.records, s.flights_cleaned, s.passages);
  out += "rejected while reading: " + s.read_rejections.summary() + "\n";
  out += "rejected while cleaning: " + s.cleaning_rejections.summary() + "\n";
  out += line("window: %zu flights in the TMA, %zu replayed (%zu arrivals, %zu departures); left out: %zu of unknown "
              "role, %zu without a sample in the window; %zu incomplete samples dropped\n",
              c.passages_in_window, s.flights_planned, s.arrivals, s.departures, c.unknown_role, c.no_samples,
              c.incomplete_samples);
  if (c.shortened_ids + c.cut_callsigns + s.surrogate_types > 0) {
    out += line("feed bounds: %zu ids shortened, %zu callsigns cut; %zu types without performance data (surrogate "
                "mass)\n",
                c.shortened_ids, c.cut_callsigns, s.surrogate_types);
  }
  out += line("published: %zu of %zu samples (%zu refused) in %zu frames, %zu flights, %zu disposed", p.samples,
              c.samples, p.failed, p.frames, p.flights_started, p.disposed);
  if (p.frames > 0) {
    out += ", " + traffic::format_iso8601_utc(p.first_time_s) + " to " + traffic::format_iso8601_utc(p.last_time_s);
  }
  out += line("\nwall time: %.1f s%s\n", p.wall_s, p.stopped ? " (stopped early)" : "");
  return out;
}

} // namespace tma::replay
