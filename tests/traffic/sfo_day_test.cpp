// The SFO day (652 flights): the readers, cleaning and TMA clipping against an independent
// count from the raw files. The day is read and cleaned once per process.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <set>

#include "adapters/geodesy/local_frame.hpp"
#include "adapters/traffic/ourairports.hpp"
#include "adapters/traffic/resample.hpp"
#include "adapters/traffic/sfo_swim_reader.hpp"
#include "adapters/traffic/swim_altitude.hpp"
#include "adapters/traffic/tma_clip.hpp"
#include "adapters/traffic/track_cleaner.hpp"
#include "adapters/traffic/utc_time.hpp"
#include "sfo_independent_count.hpp"

namespace tma::traffic {
namespace {

const std::string kData = TMA_SHARED_DATA_DIR;
const std::string kSfo = kData + "/sfo-swim-2020-03-02";
constexpr double kRadiusM = 50000;

struct SfoDay {
  Airport airport;
  std::unique_ptr<geodesy::LocalFrame> frame;
  ReadResult read;
  std::size_t flights_read = 0;
  RejectionLog cleaning;
  std::vector<Track> tracks;          ///< cleaned
  std::vector<TmaPassage> passages;   ///< 50 km
};

class TrafficSfoDay : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto start = std::chrono::steady_clock::now();
    day_ = std::make_unique<SfoDay>();
    AirportOptions ao;
    ao.arrival_runway = "28L";
    ao.departure_runway = "1R";
    ao.tma_radius_m = kRadiusM;
    day_->airport = load_ourairports_airport(kData + "/airports/ourairports-runways.csv", "KSFO", ao);
    day_->frame = std::make_unique<geodesy::LocalFrame>(geodesy::make_local_frame(day_->airport));
    day_->read = read_sfo_swim(kSfo);
    day_->flights_read = day_->read.tracks.size();
    day_->tracks = day_->read.tracks;
    clean_tracks(day_->tracks, *day_->frame, CleaningSettings{}, day_->cleaning);
    for (const Track& t : day_->tracks) {
      if (auto p = clip_to_tma(t, kRadiusM)) day_->passages.push_back(std::move(*p));
    }
    std::cout << "SFO day read, cleaned and clipped in "
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s; cleaning "
              << day_->cleaning.summary() << "\n";
  }
  static void TearDownTestSuite() { day_.reset(); }

  static const TmaPassage* passage_of(const std::string& id) {
    for (const TmaPassage& p : day_->passages) {
      if (p.track.flight_id == id) return &p;
    }
    return nullptr;
  }

  static inline std::unique_ptr<SfoDay> day_;
};

TEST_F(TrafficSfoDay, ReadsEveryFlightAndPoint) {
  EXPECT_EQ(day_->flights_read, 652u);
  EXPECT_EQ(day_->read.records, 78678u);
  EXPECT_EQ(day_->read.points, 78678u);
  EXPECT_EQ(day_->read.rejections.total(), 0u) << day_->read.rejections.summary();
  std::size_t arrivals = 0;
  for (const Track& t : day_->read.tracks) {
    EXPECT_EQ(t.role_source, RoleSource::FlightRecord);
    arrivals += t.role == TrackRole::Arrival;
  }
  EXPECT_EQ(arrivals, 328u);
  EXPECT_EQ(day_->tracks.size(), 652u) << day_->cleaning.summary();  // cleaning drops no flight
}

// Arrivals and departures entering the 50 km TMA per UTC hour: the library's count against a
// count from the raw files by another method (sfo_independent_count.hpp). The sphere of the
// other method and the library's ellipsoid disagree on distances by up to 0.3 %, so a flight
// whose closest raw point is within 0.5 % of the radius may be in one count and not the
// other: such boundary flights are named and left out of the comparison, and must be few.
TEST_F(TrafficSfoDay, PerHourCountsMatchAnIndependentCount) {
  using Counts = std::map<long long, std::pair<int, int>>;  // hour since 1970 -> arrivals, departures
  auto add = [](Counts& counts, double entry_time_s, TrackRole role) {
    auto& c = counts[static_cast<long long>(std::floor(entry_time_s / 3600))];
    if (role == TrackRole::Arrival) ++c.first;
    if (role == TrackRole::Departure) ++c.second;
  };
  std::set<std::string> boundary;
  std::map<std::string, test::RawEntry> raw_by_id;
  for (const test::RawEntry& e : test::raw_tma_entries(kSfo, day_->airport.ref_lat_deg, day_->airport.ref_lon_deg, kRadiusM)) {
    raw_by_id[e.flight_id] = e;
    if (std::fabs(e.closest_m - kRadiusM) < 0.005 * kRadiusM) {
      boundary.insert(e.flight_id);
      std::cout << "boundary flight " << e.flight_id << ": closest raw point " << e.closest_m << " m (sphere)\n";
    }
  }
  Counts ours, raw;
  for (const TmaPassage& p : day_->passages) {
    if (!boundary.count(p.track.flight_id)) add(ours, p.entry_time_s, p.track.role);
  }
  for (const auto& [id, e] : raw_by_id) {
    if (!e.enters || boundary.count(id)) continue;
    add(raw, e.entry_time_s, e.event == "A" ? TrackRole::Arrival : e.event == "D" ? TrackRole::Departure : TrackRole::Unknown);
  }
  EXPECT_LE(boundary.size(), 3u);

  std::cout << "hour (UTC)      arrivals departures   (independent)\n";
  int arrivals = 0, departures = 0;
  for (const auto& [hour, c] : ours) {
    const auto r = raw.count(hour) ? raw.at(hour) : std::pair<int, int>{0, 0};
    std::cout << format_iso8601_utc(static_cast<double>(hour) * 3600).substr(0, 13) << "    " << c.first << "  "
              << c.second << "   (" << r.first << "  " << r.second << ")\n";
    arrivals += c.first;
    departures += c.second;
  }
  std::cout << "total           " << arrivals << "  " << departures << "\n";
  EXPECT_EQ(ours, raw);
  // Every flight the other method sees entering, the library sees entering within seconds:
  // its time is linear in distance over a raw segment (up to 60 s), not in position, which
  // on a segment crossing the circle obliquely moves it by several seconds.
  for (const TmaPassage& p : day_->passages) {
    const auto it = raw_by_id.find(p.track.flight_id);
    ASSERT_NE(it, raw_by_id.end()) << p.track.flight_id;
    if (boundary.count(p.track.flight_id)) continue;
    EXPECT_TRUE(it->second.enters) << p.track.flight_id;
    EXPECT_NEAR(p.entry_time_s, it->second.entry_time_s, 15.0) << p.track.flight_id;
  }
}

// One arrival followed in detail: its entry lies on the raw segment that crosses the circle.
TEST_F(TrafficSfoDay, ChosenFlightEntryMatchesItsRawRecord) {
  const std::string id = "1712360083";  // an arrival from outside the TMA
  const TmaPassage* p = passage_of(id);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->track.role, TrackRole::Arrival);
  EXPECT_FALSE(p->starts_inside);
  EXPECT_TRUE(p->ends_inside);
  const std::vector<test::RawPoint> raw = test::raw_path_points(kSfo + "/data/171/236/008/3/" + id + "-alt-swim-path.geojson");
  const double lat0 = day_->airport.ref_lat_deg, lon0 = day_->airport.ref_lon_deg;
  std::size_t in = 0;
  while (in < raw.size() && test::haversine_m(lat0, lon0, raw[in].lat_deg, raw[in].lon_deg) > kRadiusM) ++in;
  ASSERT_GT(in, 0u);
  ASSERT_LT(in, raw.size());
  const test::RawPoint& a = raw[in - 1];
  const test::RawPoint& b = raw[in];
  // Entry time between the two raw points, position on the raw segment at that time.
  EXPECT_GT(p->entry_time_s, a.time_s);
  EXPECT_LT(p->entry_time_s, b.time_s);
  const double s = (p->entry_time_s - a.time_s) / (b.time_s - a.time_s);
  EXPECT_NEAR(p->entry.lat_deg, a.lat_deg + s * (b.lat_deg - a.lat_deg), 1e-9);
  EXPECT_NEAR(p->entry.lon_deg, a.lon_deg + s * (b.lon_deg - a.lon_deg), 1e-9);
  // On the circle: ellipsoid (library) against sphere (here) differ by well under 0.5 %.
  EXPECT_NEAR(test::haversine_m(lat0, lon0, p->entry.lat_deg, p->entry.lon_deg), kRadiusM, 150.0);
  // The entry altitude is between the two raw altitudes.
  const double alt_a = parse_swim_altitude(a.altitude).altitude_ft * 0.3048;
  const double alt_b = parse_swim_altitude(b.altitude).altitude_ft * 0.3048;
  EXPECT_GE(p->entry.altitude_msl_m, std::min(alt_a, alt_b) - 1e-6);
  EXPECT_LE(p->entry.altitude_msl_m, std::max(alt_a, alt_b) + 1e-6);
  // The first recorded point of the passage is the raw point, unchanged.
  const TrackPoint& first = p->track.points.at(1);
  EXPECT_DOUBLE_EQ(first.time_s, b.time_s);
  EXPECT_DOUBLE_EQ(first.lat_deg, b.lat_deg);
  EXPECT_DOUBLE_EQ(first.lon_deg, b.lon_deg);
  EXPECT_DOUBLE_EQ(first.altitude_msl_m, alt_b);
  std::cout << "flight " << id << " (" << p->track.callsign << ", " << p->track.icao_type << ") enters at "
            << format_iso8601_utc(p->entry_time_s) << ", " << p->entry.z_m << " m above the field, "
            << p->entry.tas_mps << " m/s\n";
}

// The cleaned passages are fit for a replay: finite states at the service's interval.
TEST_F(TrafficSfoDay, PassagesResampleToFiniteStates) {
  std::size_t samples = 0;
  for (const TmaPassage& p : day_->passages) {
    const Track r = resample(p.track, {10.0, 300.0});
    for (const TrackPoint& q : r.points) {
      ASSERT_TRUE(std::isfinite(q.x_m) && std::isfinite(q.y_m) && std::isfinite(q.z_m)) << p.track.flight_id;
      ASSERT_TRUE(std::isfinite(q.tas_mps) && std::isfinite(q.heading_chi_rad)) << p.track.flight_id;
      ++samples;
    }
  }
  EXPECT_GT(samples, 10u * day_->passages.size());
}

// The approach files keep Pacific Standard Time: merged, they replace the path's final part.
TEST(TrafficSfoApproach, MergesOnThePacificClock) {
  const std::string dir = kSfo + "/data/171/236/009/9/";
  SfoSwimOptions o;
  ReadResult path_only, merged;
  read_sfo_swim_flight(dir + "1712360099.geojson", o, path_only);
  o.merge_approach = true;
  read_sfo_swim_flight(dir + "1712360099.geojson", o, merged);
  ASSERT_EQ(path_only.tracks.size(), 1u);
  ASSERT_EQ(merged.tracks.size(), 1u);
  EXPECT_EQ(merged.rejections.total(), 0u) << merged.rejections.summary();
  // The approach file's first time is 1583140410 (09:13 "UTC", 14:07 before the path begins).
  const std::vector<TrackPoint>& pts = merged.tracks.front().points;
  double first_approach = 1e300;
  for (const TrackPoint& p : pts) {
    if (is_known(p.altitude_msl_m) && p.time_s == 1583140410.0 + 8 * 3600) first_approach = p.time_s;
  }
  EXPECT_EQ(first_approach, 1583140410.0 + 8 * 3600);
  const double path_end = path_only.tracks.front().points.back().time_s;
  EXPECT_NEAR(pts.back().time_s, path_end, 900);
  EXPECT_GT(pts.size(), path_only.tracks.front().points.size() + 400);  // 504 approach points
}

} // namespace
} // namespace tma::traffic
