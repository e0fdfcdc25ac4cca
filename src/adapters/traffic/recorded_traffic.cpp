#include "recorded_traffic.hpp"

#include <algorithm>

#include "adapters/geodesy/local_frame.hpp"
#include "track_cleaner.hpp"

namespace tma::traffic {

namespace {

void read_clean_clip(RecordedTraffic& r, const DatasetSpec& dataset, const CleaningSettings& cleaning,
                     double tma_radius_m) {
  const geodesy::LocalFrame frame = geodesy::make_local_frame(r.airport);
  ReadResult read = read_dataset(dataset);
  r.flights_read = read.tracks.size();
  r.records = read.records;
  r.read_rejections = read.rejections;
  clean_tracks(read.tracks, frame, cleaning, r.cleaning_rejections);
  r.flights_cleaned = read.tracks.size();
  for (const Track& t : read.tracks) {
    if (auto p = clip_to_tma(t, tma_radius_m)) r.passages.push_back(std::move(*p));
  }
  std::stable_sort(r.passages.begin(), r.passages.end(),
                   [](const TmaPassage& a, const TmaPassage& b) { return a.entry_time_s < b.entry_time_s; });
}

} // namespace

RecordedTraffic load_recorded_traffic(const DatasetSpec& dataset, const std::filesystem::path& runways_csv,
                                      const AirportOptions& airport, const CleaningSettings& cleaning) {
  RecordedTraffic r;
  r.airport = load_ourairports_airport(runways_csv, dataset.airport_icao, airport);
  read_clean_clip(r, dataset, cleaning, airport.tma_radius_m);
  return r;
}

RecordedTraffic load_recorded_traffic(const DatasetSpec& dataset, const Airport& airport,
                                      const CleaningSettings& cleaning) {
  RecordedTraffic r;
  r.airport = airport;
  read_clean_clip(r, dataset, cleaning, static_cast<double>(airport.tma_radius_m));
  return r;
}

} // namespace tma::traffic
