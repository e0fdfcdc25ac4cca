// tma-refly's run (tools/tma-refly/refly_run.hpp): a small window of the shared SFO day
// flown end to end on a tiny solver, and the table's columns adding up.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "adapters/traffic/utc_time.hpp"
#include "refly_run.hpp"
#include "refly_table.hpp"

namespace tma::refly {
namespace {

TEST(ReflyTable, TotalsAreTheSumsOfTheRows) {
  std::vector<ReflyRow> rows(4);
  const double fs[4] = {100, 250, 80, 0}, f1[4] = {120, 240, 100, 0}, f2[4] = {140, 260, 90, 0};
  for (int i = 0; i < 3; ++i) {
    rows[i].simulated = true;
    rows[i].fs_kg = fs[i];
    rows[i].f1_kg = f1[i];
    rows[i].f2_kg = f2[i];
    rows[i].mean_kg = 0.5 * (f1[i] + f2[i]);
    rows[i].saving_pct = saving_pct(fs[i], rows[i].mean_kg);
    rows[i].finished_in_window = i != 2;
  }
  rows[0].outcome = "landed";
  rows[1].outcome = "exited + lost separation";
  rows[1].separation_loss_steps = 2;
  rows[2].outcome = "landed after the window's end";
  rows[3].outcome = "not flown: neither arrival nor departure";
  const ReflyTotals t = sum_rows(rows);
  EXPECT_EQ(t.flights, 4);
  EXPECT_EQ(t.simulated, 3);
  EXPECT_EQ(t.not_flown, 1);
  EXPECT_EQ(t.landed, 1);
  EXPECT_EQ(t.exited, 1);
  EXPECT_EQ(t.finished_after_window, 1);
  EXPECT_EQ(t.lost_separation, 1);
  EXPECT_DOUBLE_EQ(t.fs_kg, 430);
  EXPECT_DOUBLE_EQ(t.f1_kg, 460);
  EXPECT_DOUBLE_EQ(t.f2_kg, 490);
  EXPECT_DOUBLE_EQ(t.mean_kg, 475);
  EXPECT_DOUBLE_EQ(t.saving_pct, 100 * (1 - 430.0 / 475.0));
  EXPECT_DOUBLE_EQ(t.co2_saved_kg, 3.16 * 45);
  EXPECT_DOUBLE_EQ(rows[0].saving_pct, 100 * (1 - 100.0 / 130.0));
  EXPECT_TRUE(std::isnan(saving_pct(10, 0)));
}

TEST(ReflyRun, SmallWindowFliesEndToEndAndItsTableAddsUp) {
  ReflyOptions o;
  o.dataset.format = traffic::DatasetFormat::SfoSwim;
  o.dataset.path = std::string(TMA_SHARED_DATA_DIR) + "/sfo-swim-2020-03-02";
  o.airport_path = std::string(TMA_SOURCE_DIR) + "/config/airports/ksfo.yaml";
  o.solver_path = std::string(TMA_SOURCE_DIR) + "/config/solver/test.yaml";
  o.from_s = *traffic::parse_iso8601_utc("2020-03-02T13:00:00Z");
  o.to_s = *traffic::parse_iso8601_utc("2020-03-02T13:10:00Z");
  o.openap_dir = std::string(TMA_SHARED_DATA_DIR) + "/openap";  // real types: B738, B772
  o.solver.particles = 32;
  o.solver.iterations = 4;
  o.solver.threads = 2;
  o.grace_s = 600;
  o.out_dir = (std::filesystem::temp_directory_path() / "tma_refly_run_test").string();
  std::ostringstream out;
  ReflyRun run;
  run_refly_tool(o, out, nullptr, &run);
  const ReflyTable& t = run.table;
  ASSERT_GE(t.rows.size(), 2u);
  ASSERT_LE(t.rows.size(), 3u);
  double fs = 0, f1 = 0, f2 = 0, mean = 0;
  for (const ReflyRow& r : t.rows) {
    ASSERT_TRUE(r.simulated) << r.id << " " << r.outcome;
    EXPECT_FALSE(r.outcome.empty());
    EXPECT_GT(r.fs_kg, 0) << r.id;
    EXPECT_GT(r.f1_kg, 0) << r.id;
    EXPECT_GT(r.f2_kg, 0) << r.id;
    EXPECT_DOUBLE_EQ(r.mean_kg, 0.5 * (r.f1_kg + r.f2_kg));
    EXPECT_NEAR(r.saving_pct, 100 * (1 - r.fs_kg / r.mean_kg), 1e-9);
    fs += r.fs_kg;
    f1 += r.f1_kg;
    f2 += r.f2_kg;
    mean += r.mean_kg;
  }
  EXPECT_NEAR(t.totals.fs_kg, fs, 1e-9);
  EXPECT_NEAR(t.totals.f1_kg, f1, 1e-9);
  EXPECT_NEAR(t.totals.f2_kg, f2, 1e-9);
  EXPECT_NEAR(t.totals.mean_kg, mean, 1e-9);
  EXPECT_NEAR(t.totals.saving_pct, 100 * (1 - fs / mean), 1e-9);
  EXPECT_NEAR(t.totals.co2_fs_kg, 3.16 * fs, 1e-6);
  EXPECT_EQ(t.totals.landed + t.totals.exited + t.totals.finished_after_window + t.totals.not_finished +
                t.totals.failed,
            t.totals.simulated);
  // F_s is the plant's fuel of each aircraft.
  EXPECT_NEAR(t.totals.fs_kg, run.sim.total_fuel_kg, 1e-6);
  // The files tma-sim and tma-plot read, and the tables.
  for (const char* f : {"scenario.yaml", "airport.yaml", "results.json", "trajectory.csv", "table.csv", "table.md"}) {
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(o.out_dir) / f)) << f;
  }
  std::ifstream csv(std::filesystem::path(o.out_dir) / "table.csv");
  std::string line;
  int lines = 0;
  while (std::getline(csv, line)) ++lines;
  EXPECT_EQ(lines, static_cast<int>(t.rows.size()) + 2);  // header, rows, total
  std::filesystem::remove_all(o.out_dir);
}

} // namespace
} // namespace tma::refly
