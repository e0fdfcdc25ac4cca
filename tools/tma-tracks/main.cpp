/// tma-tracks: for a recorded data set, an airport, a TMA radius and a time window, lists the
/// flights that enter the TMA (id, callsign, role, type, entry/exit times UTC) and writes them
/// as CSV, so that a user sees what a replay of that window will contain.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <vector>

#include "adapters/geodesy/local_frame.hpp"
#include "adapters/traffic/ourairports.hpp"
#include "adapters/traffic/passage_csv.hpp"
#include "adapters/traffic/tma_clip.hpp"
#include "adapters/traffic/track_cleaner.hpp"
#include "adapters/traffic/utc_time.hpp"
#include "tracks_options.hpp"

namespace {

using namespace tma;

bool selected(const traffic::TmaPassage& p, const tools::TracksOptions& o) {
  constexpr double kOpen = std::numeric_limits<double>::infinity();
  const double from = o.from_s.value_or(-kOpen), to = o.to_s.value_or(kOpen);
  if (o.select == tools::WindowSelect::Entered) return p.entry_time_s >= from && p.entry_time_s < to;
  return p.exit_time_s >= from && p.entry_time_s < to;
}

void print_passage(const traffic::TmaPassage& p) {
  const traffic::Track& t = p.track;
  std::printf("%-38s %-9s %-9s %-5s %s%s  %s%s\n", t.flight_id.c_str(), t.callsign.empty() ? "-" : t.callsign.c_str(),
              traffic::to_string(t.role), t.icao_type.empty() ? "-" : t.icao_type.c_str(),
              traffic::format_iso8601_utc(p.entry_time_s).c_str(), p.starts_inside ? "*" : " ",
              traffic::format_iso8601_utc(p.exit_time_s).c_str(), p.ends_inside ? "*" : " ");
}

int run(const tools::TracksOptions& o) {
  traffic::AirportOptions ao;
  ao.arrival_runway = o.arrival_runway;
  ao.departure_runway = o.departure_runway;
  ao.tma_radius_m = o.tma_radius_m;
  const Airport airport = traffic::load_ourairports_airport(o.runways_csv, o.dataset.airport_icao, ao);
  const geodesy::LocalFrame frame = geodesy::make_local_frame(airport);

  traffic::ReadResult read = traffic::read_dataset(o.dataset);
  const std::size_t flights_read = read.tracks.size();
  traffic::RejectionLog cleaning;
  traffic::clean_tracks(read.tracks, frame, o.cleaning, cleaning);

  std::vector<traffic::TmaPassage> passages;
  for (const traffic::Track& t : read.tracks) {
    auto p = traffic::clip_to_tma(t, o.tma_radius_m);
    if (p && selected(*p, o)) passages.push_back(std::move(*p));
  }
  std::stable_sort(passages.begin(), passages.end(),
                   [](const auto& a, const auto& b) { return a.entry_time_s < b.entry_time_s; });

  if (!o.quiet) {
    std::printf("%-38s %-9s %-9s %-5s %-21s %-21s\n", "flight", "callsign", "role", "type", "entry (UTC)",
                "exit (UTC)");
    for (const auto& p : passages) print_passage(p);
    std::printf("(* the track starts or ends inside the TMA)\n");
  }
  std::size_t arrivals = 0, departures = 0;
  for (const auto& p : passages) {
    arrivals += p.track.role == traffic::TrackRole::Arrival;
    departures += p.track.role == traffic::TrackRole::Departure;
  }
  std::printf("%s: %zu flights read (%zu point records), %zu after cleaning; %zu in the %.0f km TMA of %s "
              "(%zu arrivals, %zu departures, %zu unknown)\n",
              o.dataset.path.string().c_str(), flights_read, read.records, read.tracks.size(), passages.size(),
              o.tma_radius_m / 1000.0, airport.name.c_str(), arrivals, departures,
              passages.size() - arrivals - departures);
  std::printf("rejected while reading: %s\nrejected while cleaning: %s\n", read.rejections.summary().c_str(),
              cleaning.summary().c_str());
  for (const std::string& m : read.rejections.messages()) std::fprintf(stderr, "  %s\n", m.c_str());

  if (!o.csv_out.empty()) {
    std::ofstream out(o.csv_out);
    if (!out) throw std::runtime_error(o.csv_out.string() + ": cannot write");
    traffic::write_passages_csv(out, passages);
    std::printf("wrote %s\n", o.csv_out.string().c_str());
  }
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  int exit_code = 0;
  const auto options = tma::tools::parse_tracks_options(argc, argv, exit_code);
  if (!options) return exit_code;
  try {
    return run(*options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tma-tracks: %s\n", e.what());
    return 1;
  }
}
