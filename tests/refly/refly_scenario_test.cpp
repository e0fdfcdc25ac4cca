// The scenario of a recorded window (adapters/refly): which flights, where and when they
// enter, the runways in use; on the shared SFO day (2020-03-02, config/airports/ksfo.yaml).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "adapters/config/scenario_config.hpp"
#include "adapters/geodesy/local_frame.hpp"
#include "adapters/refly/refly_scenario.hpp"
#include "adapters/refly/scenario_yaml.hpp"
#include "adapters/traffic/track_cleaner.hpp"
#include "adapters/traffic/utc_time.hpp"
#include "core/angles.hpp"
#include "core/entry_states.hpp"
#include "refly_data.hpp"

namespace tma::refly {
namespace {

// A short window of the SFO morning: flights entering, departures taking off, and flights
// already inside at its start.
double from_s() { return *traffic::parse_iso8601_utc("2020-03-02T16:00:00Z"); }
double to_s() { return *traffic::parse_iso8601_utc("2020-03-02T16:20:00Z"); }

ReflyScenario window_scenario(performance::PerformanceCatalog& catalog) {
  ReflySettings s;
  s.from_s = from_s();
  s.to_s = to_s();
  return build_refly_scenario(test::sfo_day().passages, test::sfo_day().airport, catalog, ModelSettings{}, s);
}

// Independent of the TMA clip and the window selection: the cleaned tracks read again, and a
// flight counted when its track, followed along straight segments at 1 s, is inside the
// circle at some time of the window.
std::set<std::string> independent_count(double from, double to, double radius_m) {
  traffic::DatasetSpec d;
  d.format = traffic::DatasetFormat::SfoSwim;
  d.path = test::sfo_data_dir();
  d.airport_icao = "KSFO";
  traffic::ReadResult read = traffic::read_dataset(d);
  traffic::RejectionLog rejected;
  traffic::clean_tracks(read.tracks, geodesy::make_local_frame(test::sfo_day().airport), traffic::CleaningSettings{},
                        rejected);
  std::set<std::string> ids;
  for (const traffic::Track& t : read.tracks) {
    const auto& p = t.points;
    bool inside = false;
    for (std::size_t k = 0; k + 1 < p.size() && !inside; ++k) {
      const double a = std::max(p[k].time_s, from), b = std::min(p[k + 1].time_s, to);
      if (a > b || p[k + 1].time_s <= p[k].time_s) continue;
      for (double tt = a; tt <= b && tt < to && !inside; tt += 1.0) {
        const double f = (tt - p[k].time_s) / (p[k + 1].time_s - p[k].time_s);
        inside = std::hypot(p[k].x_m + f * (p[k + 1].x_m - p[k].x_m), p[k].y_m + f * (p[k + 1].y_m - p[k].y_m)) <= radius_m;
      }
    }
    if (inside) ids.insert(t.flight_id);
  }
  return ids;
}

TEST(ReflyScenario, HoldsExactlyTheFlightsAnIndependentCountFinds) {
  performance::PerformanceCatalog catalog;
  const ReflyScenario s = window_scenario(catalog);
  std::set<std::string> ids;
  for (const ReflyFlight& f : s.flights) EXPECT_TRUE(ids.insert(f.flight_id).second) << f.flight_id;
  for (const SkippedPassage& k : s.skipped) EXPECT_TRUE(ids.insert(k.flight_id).second) << k.flight_id;
  EXPECT_EQ(ids.size(), s.passages_in_window);
  EXPECT_EQ(s.flights.size(), s.scenario.aircraft.size());
  const std::set<std::string> expected = independent_count(from_s(), to_s(), test::sfo_day().airport.tma_radius_m);
  EXPECT_GE(expected.size(), 5u);
  EXPECT_EQ(ids, expected);
}

TEST(ReflyScenario, ArrivalsEnterAtTheirRecordedEntrySample) {
  performance::PerformanceCatalog catalog;
  const ReflyScenario s = window_scenario(catalog);
  int entries = 0, at_start = 0;
  for (std::size_t i = 0; i < s.flights.size(); ++i) {
    const ReflyFlight& f = s.flights[i];
    const ScenarioAircraft& a = s.scenario.aircraft[i];
    if (f.role != Role::Arrival) continue;
    const auto p = std::find_if(test::sfo_day().passages.begin(), test::sfo_day().passages.end(),
                                [&](const traffic::TmaPassage& q) { return q.track.flight_id == f.flight_id; });
    ASSERT_NE(p, test::sfo_day().passages.end());
    if (f.start == StartKind::TmaEntry) {
      ++entries;
      EXPECT_EQ(f.start_time_s, p->entry_time_s);
      EXPECT_EQ(a.entry_step, std::lround((p->entry_time_s - from_s()) / 10.0)) << f.flight_id;
      EXPECT_FLOAT_EQ(a.initial.x_m, static_cast<real>(p->entry.x_m));
      EXPECT_FLOAT_EQ(a.initial.y_m, static_cast<real>(p->entry.y_m));
      EXPECT_FLOAT_EQ(a.initial.z_m, static_cast<real>(p->entry.z_m));
      EXPECT_FLOAT_EQ(a.initial.tas_mps, static_cast<real>(p->entry.tas_mps));
      EXPECT_FLOAT_EQ(a.initial.chi_rad, static_cast<real>(p->entry.heading_chi_rad));
      EXPECT_NEAR(std::hypot(a.initial.x_m, a.initial.y_m), s.airport.tma_radius_m, 1.0);  // on the boundary
    } else {
      ASSERT_EQ(f.start, StartKind::WindowStart);
      ++at_start;
      EXPECT_LT(p->entry_time_s, from_s());
      EXPECT_EQ(a.entry_step, 0);
      EXPECT_LT(std::hypot(a.initial.x_m, a.initial.y_m), s.airport.tma_radius_m);
      // The state at the start lies between the recorded points around it.
      const auto& pts = p->track.points;
      const auto after = std::find_if(pts.begin(), pts.end(), [](const traffic::TrackPoint& q) { return q.time_s >= from_s(); });
      ASSERT_TRUE(after != pts.begin() && after != pts.end());
      const traffic::TrackPoint& b = *(after - 1);
      EXPECT_LE(a.initial.z_m, std::max(b.z_m, after->z_m) + 1e-3);
      EXPECT_GE(a.initial.z_m, std::min(b.z_m, after->z_m) - 1e-3);
    }
    // SPEC masses of the catalogue's model.
    EXPECT_FLOAT_EQ(a.initial.mass_kg, arrival_mass_kg(catalog.table().at(static_cast<std::size_t>(a.perf_index))));
  }
  EXPECT_GE(entries, 1);
  EXPECT_GE(at_start, 1);
}

TEST(ReflyScenario, DeparturesStartFromTheRunwayAtTheirTakeOffTimes) {
  performance::PerformanceCatalog catalog;
  const ReflyScenario s = window_scenario(catalog);
  int from_runway = 0;
  for (std::size_t i = 0; i < s.flights.size(); ++i) {
    const ReflyFlight& f = s.flights[i];
    const ScenarioAircraft& a = s.scenario.aircraft[i];
    if (f.role != Role::Departure || f.start != StartKind::Runway) continue;
    ++from_runway;
    const auto p = std::find_if(test::sfo_day().passages.begin(), test::sfo_day().passages.end(),
                                [&](const traffic::TmaPassage& q) { return q.track.flight_id == f.flight_id; });
    ASSERT_NE(p, test::sfo_day().passages.end());
    EXPECT_TRUE(p->starts_inside);
    EXPECT_EQ(f.start_time_s, p->track.points.front().time_s);
    EXPECT_EQ(a.entry_step, std::lround((p->track.points.front().time_s - from_s()) / 10.0));
    const AircraftState want =
        departure_entry_state(s.airport, catalog.table().at(static_cast<std::size_t>(a.perf_index)));
    EXPECT_EQ(a.initial.x_m, want.x_m);
    EXPECT_EQ(a.initial.y_m, want.y_m);
    EXPECT_EQ(a.initial.z_m, want.z_m);
    // Its bearing is where the recording left the TMA.
    if (!p->ends_inside) {
      EXPECT_NEAR(a.desired_bearing_rad, std::atan2(p->exit.y_m, p->exit.x_m), 1e-5);
      // ... at the height it left with.
      EXPECT_NEAR(a.target_alt_m, std::clamp(p->exit.z_m, 500.0, 15000.0), 1e-2);
    }
  }
  EXPECT_GE(from_runway, 2);
  // Entry steps follow take-off order.
  std::vector<std::pair<double, int>> order;
  for (std::size_t i = 0; i < s.flights.size(); ++i) {
    if (s.flights[i].start == StartKind::Runway) order.emplace_back(s.flights[i].start_time_s, s.scenario.aircraft[i].entry_step);
  }
  std::sort(order.begin(), order.end());
  for (std::size_t k = 1; k < order.size(); ++k) EXPECT_LE(order[k - 1].second, order[k].second);
}

TEST(ReflyScenario, RunwaysInUseComeFromTheData) {
  performance::PerformanceCatalog catalog;
  const ReflyScenario s = window_scenario(catalog);
  // 2020-03-02: arrivals on 28L/28R, departures from 1L/1R (shared/data/README.md).
  EXPECT_TRUE(s.airport.arrival_runway == "28L" || s.airport.arrival_runway == "28R") << s.airport.arrival_runway;
  EXPECT_TRUE(s.airport.departure_runway == "1L" || s.airport.departure_runway == "1R") << s.airport.departure_runway;
  EXPECT_NE(s.arrival_runway_why.find("data"), std::string::npos);
  // Asked for, it is used.
  ReflySettings asked;
  asked.from_s = from_s();
  asked.to_s = to_s();
  asked.arrival_runway = "28R";
  asked.departure_runway = "1L";
  const ReflyScenario t = build_refly_scenario(test::sfo_day().passages, test::sfo_day().airport, catalog, ModelSettings{}, asked);
  EXPECT_EQ(t.airport.arrival_runway, "28R");
  EXPECT_EQ(t.airport.departure_runway, "1L");
  asked.arrival_runway = "99X";
  EXPECT_THROW(build_refly_scenario(test::sfo_day().passages, test::sfo_day().airport, catalog, ModelSettings{}, asked),
               std::out_of_range);
}

TEST(ReflyScenario, RunwayEndOfAPointOnFinal) {
  const Airport& a = test::sfo_day().airport;
  const Runway& r = a.runway("28L");
  traffic::TrackPoint p;
  // 5 km out on the 28L centreline, flying the landing heading.
  p.x_m = r.threshold_x_m - 5000 * std::cos(r.landing_chi_rad);
  p.y_m = r.threshold_y_m - 5000 * std::sin(r.landing_chi_rad);
  p.track_chi_rad = r.landing_chi_rad;
  EXPECT_EQ(runway_end_of(a, p, true), "28L");
  p.track_chi_rad = r.landing_chi_rad + kPi;  // the other way: not on final
  EXPECT_EQ(runway_end_of(a, p, true), "");
}

TEST(ReflyScenario, YamlReadsBackTheSameScenario) {
  performance::PerformanceCatalog catalog;
  const ReflyScenario s = window_scenario(catalog);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tma_refly_yaml_test";
  std::filesystem::create_directories(dir);
  write_airport_yaml((dir / "airport.yaml").string(), s.airport);
  write_scenario_yaml((dir / "scenario.yaml").string(), s, "airport.yaml", "", "{kind: correlated}", 2);
  const config::ScenarioConfig c = config::load_scenario_config(
      (dir / "scenario.yaml").string(), ModelSettings{}, [&](const std::string& t) { return catalog.resolve(t).index; },
      [&](int i) -> const PerformanceParams& { return catalog.table().at(static_cast<std::size_t>(i)); });
  EXPECT_EQ(c.airport.arrival_runway, s.airport.arrival_runway);
  EXPECT_EQ(c.airport.departure_runway, s.airport.departure_runway);
  EXPECT_EQ(c.scenario.max_steps, s.scenario.max_steps);
  ASSERT_EQ(c.scenario.aircraft.size(), s.scenario.aircraft.size());
  for (std::size_t i = 0; i < c.scenario.aircraft.size(); ++i) {
    const ScenarioAircraft& x = c.scenario.aircraft[i];
    const ScenarioAircraft& y = s.scenario.aircraft[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.role, y.role);
    EXPECT_EQ(x.entry_step, y.entry_step);
    EXPECT_EQ(x.perf_index, y.perf_index);
    EXPECT_NEAR(x.initial.x_m, y.initial.x_m, 1e-2);
    EXPECT_NEAR(x.initial.y_m, y.initial.y_m, 1e-2);
    EXPECT_NEAR(x.initial.z_m, y.initial.z_m, 1e-2);
    EXPECT_NEAR(x.initial.tas_mps, y.initial.tas_mps, 1e-3);
    EXPECT_NEAR(wrap_pi(x.initial.chi_rad - y.initial.chi_rad), 0.0, 1e-5);
    EXPECT_NEAR(x.initial.mass_kg, y.initial.mass_kg, 1e-1);
    if (y.role == Role::Departure) {
      EXPECT_NEAR(wrap_pi(x.desired_bearing_rad - y.desired_bearing_rad), 0.0, 1e-5);
      EXPECT_NEAR(x.target_alt_m, y.target_alt_m, 1e-2);
      EXPECT_NEAR(x.target_tas_mps, y.target_tas_mps, 1e-3);
    }
  }
  std::filesystem::remove_all(dir);
}

} // namespace
} // namespace tma::refly
