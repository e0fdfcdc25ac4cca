/// tma-tracks: for a recorded data set, an airport, a TMA radius and a time window, lists the
/// flights that enter the TMA (id, callsign, role, type, entry/exit times UTC) and writes them
/// as CSV, so that a user sees what a replay of that window will contain.
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "adapters/traffic/passage_csv.hpp"
#include "adapters/traffic/passage_window.hpp"
#include "adapters/traffic/recorded_traffic.hpp"
#include "adapters/traffic/utc_time.hpp"
#include "tracks_options.hpp"

namespace {

using namespace tma;

void print_passage(const traffic::TmaPassage& p) {
  const traffic::Track& t = p.track;
  std::printf("%-38s %-9s %-9s %-5s %s%s  %s%s\n", t.flight_id.c_str(), t.callsign.empty() ? "-" : t.callsign.c_str(),
              traffic::to_string(t.role), t.icao_type.empty() ? "-" : t.icao_type.c_str(),
              traffic::format_iso8601_utc(p.entry_time_s).c_str(), p.starts_inside ? "*" : " ",
              traffic::format_iso8601_utc(p.exit_time_s).c_str(), p.ends_inside ? "*" : " ");
}

int run(const tools::TracksOptions& o) {
  const tools::DatasetOptions& d = o.data;
  const traffic::RecordedTraffic traffic =
      traffic::load_recorded_traffic(d.dataset, d.runways_csv, d.airport, d.cleaning);
  std::vector<traffic::TmaPassage> passages;
  for (const traffic::TmaPassage& p : traffic.passages) {
    if (traffic::in_window(p, d.window, o.select)) passages.push_back(p);
  }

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
              d.dataset.path.string().c_str(), traffic.flights_read, traffic.records, traffic.flights_cleaned,
              passages.size(), d.airport.tma_radius_m / 1000.0, traffic.airport.name.c_str(), arrivals, departures,
              passages.size() - arrivals - departures);
  std::printf("rejected while reading: %s\nrejected while cleaning: %s\n", traffic.read_rejections.summary().c_str(),
              traffic.cleaning_rejections.summary().c_str());
  for (const std::string& m : traffic.read_rejections.messages()) std::fprintf(stderr, "  %s\n", m.c_str());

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
