// tma-study end to end (tools/tma-study/study_run.hpp) on a tiny CSV data set written here
// in the trrrj columns the csv reader takes by default: seven straight-line flights at KSFO,
// a cluster of five and a quiet pair. Every flight active in each chosen window must be a
// row of its table (counted independently from the generated times), and the files exist.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "adapters/traffic/utc_time.hpp"
#include "study_run.hpp"

namespace tma::study {
namespace {

namespace fs = std::filesystem;

// config/airports/ksfo.yaml: the reference point and the runways used here (local frame, m).
constexpr double kLat0 = 37.618543875, kLon0 = -122.375478250, kElevationFt = 13;
constexpr double kPi = 3.14159265358979323846;
constexpr double kMPerDegLat = 111'014, kMPerDegLon = 88'290;  // at 37.6 deg, near enough for a test

struct Xy {
  double x, y;
};

struct Flight {
  std::string id;
  double start_s, duration_s;  ///< first and last point; both inside the TMA, on :30 s
  Xy from, to;
  double from_ft, to_ft;
};

Xy along(Xy p, double compass_deg, double d_m) {
  return {p.x + d_m * std::sin(compass_deg * kPi / 180), p.y + d_m * std::cos(compass_deg * kPi / 180)};
}

// 28L (threshold 1429.9, -714.6, landing 297.8 deg) for arrivals; 1R (-413.3, -1204.3, 27.8 deg) for departures.
Flight arrival(const std::string& id, double start_s, double off_axis_deg) {
  const Xy thr{1429.929, -714.589};
  return {id, start_s, 480, along(thr, 117.8 + off_axis_deg, 46'000), thr, 11'000, 600};
}
Flight departure(const std::string& id, double start_s) {
  const Xy thr{-413.310, -1204.294};
  return {id, start_s, 420, along(thr, 27.8, 1'500), along(thr, 27.8, 46'000), 1'000, 16'000};
}

void write_flight(std::ostream& out, const Flight& f) {
  const int intervals = static_cast<int>(f.duration_s / 20);
  const double dx = f.to.x - f.from.x, dy = f.to.y - f.from.y;
  const double gs_kt = std::hypot(dx, dy) / f.duration_s / 0.514444;
  const double track_deg = std::fmod(std::atan2(dx, dy) * 180 / kPi + 360, 360);
  const double vrate_ftmin = (f.to_ft - f.from_ft) / (f.duration_s / 60);
  for (int k = 0; k <= intervals; ++k) {
    const double s = static_cast<double>(k) / intervals;
    const double x = f.from.x + s * dx, y = f.from.y + s * dy;
    char line[256];
    std::snprintf(line, sizeof line, "%s,%s,%.7f,%.7f,%.1f,%.1f,%.1f,%.1f\n", f.id.c_str(),
                  traffic::format_iso8601_utc(f.start_s + 20.0 * k).c_str(), kLat0 + y / kMPerDegLat,
                  kLon0 + x / kMPerDegLon, kElevationFt + f.from_ft + s * (f.to_ft - f.from_ft), gs_kt, track_deg,
                  vrate_ftmin);
    out << line;
  }
}

/// Flights whose [first, last] point times meet [from, to): the window's rule, from the
/// generated times alone.
std::size_t active_in(const std::vector<Flight>& flights, double from_s, double to_s) {
  std::size_t n = 0;
  for (const Flight& f : flights) n += f.start_s + f.duration_s >= from_s && f.start_s < to_s;
  return n;
}

std::size_t data_lines(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) ++n;
  return n - 2;  // header and total
}

TEST(StudyRun, TinyCsvDayEveryActiveFlightIsARowAndTheFilesExist) {
  const double day = *traffic::parse_iso8601_utc("2021-06-01T10:00:00Z");
  const auto at = [&](int minute) { return day + 60.0 * minute + 30; };  // never on a window's whole minute
  const std::vector<Flight> flights = {
      arrival("A1", at(30), 0),  departure("D1", at(31)), arrival("A2", at(32), 15),
      arrival("A3", at(34), -15), departure("D2", at(35)), arrival("A4", at(90), 10), departure("D3", at(93))};
  const fs::path dir = fs::temp_directory_path() / "tma_study_run_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream csv(dir / "positions.csv");
    csv << "flight_id,timestamp,latitude,longitude,altitude,speed_gnd,track_gnd,vert_speed\n";
    for (const Flight& f : flights) write_flight(csv, f);
  }

  StudyOptions o;
  o.refly.dataset.format = traffic::DatasetFormat::Csv;
  o.refly.dataset.path = dir / "positions.csv";
  o.refly.airport_path = std::string(TMA_SOURCE_DIR) + "/config/airports/ksfo.yaml";
  o.refly.solver_path = std::string(TMA_SOURCE_DIR) + "/config/solver/test.yaml";
  o.refly.solver.particles = 64;
  o.refly.solver.iterations = 4;
  o.refly.solver.threads = 2;
  o.refly.solver.seed = 1;
  o.refly.grace_s = 900;
  o.windows = 2;
  o.choice.quiet_minutes = 10;
  o.choice.busy_minutes = 10;
  o.out_dir = (dir / "study").string();
  std::ostringstream out;
  const StudyResult r = run_study(o, out);

  ASSERT_EQ(r.windows.size(), 2u) << out.str();
  EXPECT_EQ(r.windows[0].window.kind, refly::WindowKind::Quiet);
  EXPECT_EQ(r.windows[1].window.kind, refly::WindowKind::Busy);
  EXPECT_GE(*std::max_element(r.series.active.begin(), r.series.active.end()), 5);  // the cluster
  std::size_t rows = 0;
  for (const WindowRun& w : r.windows) {
    SCOPED_TRACE(w.window.label() + " " + w.window.why);
    ASSERT_TRUE(w.flown) << w.error;
    const std::size_t expected = active_in(flights, w.window.from_s, w.window.to_s);
    EXPECT_GE(expected, 1u);
    EXPECT_EQ(w.run.table.rows.size(), expected);
    EXPECT_EQ(static_cast<std::size_t>(w.run.table.totals.flights), expected);
    EXPECT_EQ(data_lines(fs::path(w.dir) / "table.csv"), expected);
    for (const char* f : {"table.csv", "table.md", "scenario.yaml", "results.json", "trajectory.csv", "fuel.png",
                          "fuel.svg", "outliers.png", "outliers.svg", "outliers.md"}) {
      EXPECT_TRUE(fs::exists(fs::path(w.dir) / f)) << f;
    }
    rows += expected;
  }
  for (const char* f : {"concurrency.png", "concurrency.svg", "concurrency.csv", "totals.csv", "totals.md",
                        "windows.md", "summary.md"}) {
    EXPECT_TRUE(fs::exists(fs::path(o.out_dir) / f)) << f;
  }
  EXPECT_NE(out.str().find("| **all** |"), std::string::npos) << out.str();
  std::ifstream totals(fs::path(o.out_dir) / "totals.csv");
  std::string line, last;
  while (std::getline(totals, line)) last = line;
  EXPECT_EQ(last.rfind("\"all\",,," + std::to_string(rows) + ",", 0), 0u) << last;
  fs::remove_all(dir);
}

} // namespace
} // namespace tma::study
