// The Heathrow (CSV) and Gatwick (gzip JSON records) recordings read with no record lost.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <set>
#include <string>

#include "adapters/geodesy/local_frame.hpp"
#include "adapters/traffic/csv_track_reader.hpp"
#include "adapters/traffic/json_records_reader.hpp"
#include "adapters/traffic/ourairports.hpp"
#include "adapters/traffic/tma_clip.hpp"
#include "adapters/traffic/track_cleaner.hpp"

namespace tma::traffic {
namespace {

const std::string kData = TMA_SHARED_DATA_DIR;
const std::string kHeathrow = kData + "/egll-trrrj-2017-08-02/egll-positions-rt.csv";
const std::string kHeathrowFlights = kData + "/egll-trrrj-2017-08-02/egll-flights-rt.csv";
const std::string kGatwick = kData + "/egkk-calibration-2019-02-28/london_gatwick.json.gz";

// Data rows of a CSV, counted independently of the reader: lines after the header.
std::size_t count_data_lines(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::size_t n = 0;
  std::getline(in, line);
  while (std::getline(in, line)) n += !line.empty();
  return n;
}

TEST(TrafficRecordings, HeathrowCsvReadsEveryRow) {
  ReadResult r = read_csv_tracks(kHeathrow, trrrj_positions_format());
  EXPECT_EQ(r.records, count_data_lines(kHeathrow));
  EXPECT_EQ(r.records, 18574u);
  EXPECT_EQ(r.points, r.records) << r.rejections.summary();
  // Two rows write -Inf for a rate or altitude: that value is unknown, the row is kept.
  EXPECT_EQ(r.rejections.count(Reject::NonFiniteOptional), 3u) << r.rejections.summary();
  EXPECT_EQ(r.rejections.total(), 3u) << r.rejections.summary();
  EXPECT_EQ(r.tracks.size(), 45u);
  // "NA" and -Inf cells are missing values, not lost rows.
  std::size_t unknown_altitude = 0, unknown_vertical_rate = 0;
  for (const Track& t : r.tracks) {
    for (const TrackPoint& p : t.points) {
      unknown_altitude += !is_known(p.altitude_msl_m);
      unknown_vertical_rate += !is_known(p.vertical_rate_mps);
    }
  }
  EXPECT_EQ(unknown_altitude, 2u);       // one NA, one -Inf
  EXPECT_EQ(unknown_vertical_rate, 4u);  // two NA, two -Inf

  join_csv_flight_table(r.tracks, kHeathrowFlights, CsvFlightTableFormat{}, "EGLL", r.rejections);
  std::size_t typed = 0;
  for (const Track& t : r.tracks) {
    EXPECT_EQ(t.role, TrackRole::Arrival) << t.flight_id;
    EXPECT_EQ(t.role_source, RoleSource::FlightRecord);
    EXPECT_FALSE(t.callsign.empty()) << t.flight_id;
    typed += !t.icao_type.empty();
  }
  EXPECT_EQ(typed, 39u);  // six flights have aircraft_type "NA" in the table
}

TEST(TrafficRecordings, HeathrowCleansAndEntersTheTma) {
  ReadResult r = read_csv_tracks(kHeathrow, trrrj_positions_format());
  AirportOptions ao;
  ao.arrival_runway = "27R";
  const Airport egll = load_ourairports_airport(kData + "/airports/ourairports-runways.csv", "EGLL", ao);
  const geodesy::LocalFrame frame = geodesy::make_local_frame(egll);
  RejectionLog log;
  clean_tracks(r.tracks, frame, CleaningSettings{}, log);
  EXPECT_EQ(r.tracks.size(), 45u) << log.summary();
  // Every point lost is accounted for by a reason.
  std::size_t kept = 0;
  for (const Track& t : r.tracks) kept += t.points.size();
  EXPECT_EQ(r.points - kept, log.count(Reject::DuplicateTime) + log.count(Reject::HorizontalJump) +
                                 log.count(Reject::VerticalJump) + log.count(Reject::UnfilledAltitude))
      << log.summary();
  // The file's ground speeds include hundreds of negative values and 2,900 kt on one flight:
  // those values are replaced by speeds from the positions.
  EXPECT_GT(log.count(Reject::GroundSpeedOutOfRange), 0u);
  std::size_t entered = 0, arrivals_by_shape = 0;
  for (const Track& t : r.tracks) {
    for (const TrackPoint& p : t.points) {
      ASSERT_TRUE(std::isfinite(p.ground_speed_mps)) << t.flight_id;
      if (!(p.derived & kDerivedGroundSpeed)) {
        ASSERT_TRUE(p.ground_speed_mps >= 0 && p.ground_speed_mps <= 400) << t.flight_id;
      }
    }
    entered += clip_to_tma(t, 50000).has_value();
    arrivals_by_shape += t.role == TrackRole::Arrival;
  }
  EXPECT_EQ(entered, 45u);
  // From the shape alone 44 are arrivals. The 45th (SHT13H) lands at 12:21 and its record
  // goes on with the aircraft's next departure, so it neither starts nor ends at Heathrow.
  EXPECT_EQ(arrivals_by_shape, 44u);
  std::cout << "Heathrow cleaning: " << log.summary() << "\n";
}

TEST(TrafficRecordings, GatwickJsonReadsEveryRecord) {
  const ReadResult r = read_json_records(kGatwick, egkk_calibration_format());
  EXPECT_EQ(r.records, 2256u);
  EXPECT_EQ(r.points, 2256u) << r.rejections.summary();
  EXPECT_EQ(r.rejections.total(), 0u);
  ASSERT_EQ(r.tracks.size(), 1u);
  const Track& t = r.tracks.front();
  EXPECT_EQ(t.flight_id, "4076f1");
  EXPECT_EQ(t.callsign, "GTACN");
  EXPECT_DOUBLE_EQ(t.points.front().time_s, 1551313690.0);
  EXPECT_FALSE(is_known(t.points.front().track_true_deg));  // the file's track is not used

  AirportOptions ao;
  ao.arrival_runway = "26L";
  const Airport egkk = load_ourairports_airport(kData + "/airports/ourairports-runways.csv", "EGKK", ao);
  std::vector<Track> tracks = r.tracks;
  RejectionLog log;
  clean_tracks(tracks, geodesy::make_local_frame(egkk), CleaningSettings{}, log);
  ASSERT_EQ(tracks.size(), 1u) << log.summary();
  // A calibration flight starts and ends at Gatwick: neither an arrival nor a departure.
  EXPECT_EQ(tracks.front().role, TrackRole::Unknown);
  EXPECT_GT(tracks.front().points.size(), 2200u) << log.summary();
}

} // namespace
} // namespace tma::traffic
