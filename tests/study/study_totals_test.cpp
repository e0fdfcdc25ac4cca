// The study's totals (tools/tma-study/study_totals.hpp) add up from the per-flight rows, and
// the worst flights are the lowest savings.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "study_totals.hpp"
#include "worst_flights.hpp"

namespace tma::study {
namespace {

refly::ReflyRow flown(const std::string& id, double fs, double f1, double f2, const std::string& outcome) {
  refly::ReflyRow r;
  r.id = id;
  r.simulated = true;
  r.fs_kg = fs;
  r.f1_kg = f1;
  r.f2_kg = f2;
  r.mean_kg = 0.5 * (f1 + f2);
  r.saving_pct = refly::saving_pct(fs, r.mean_kg);
  r.outcome = outcome;
  r.finished_in_window = outcome == "landed" || outcome == "exited";
  return r;
}

std::vector<WindowRows> two_windows() {
  refly::ReflyRow skipped;
  skipped.id = "s";
  skipped.outcome = "not flown: neither arrival nor departure";
  return {{"quiet 1", 0, 1800, {flown("a", 100, 120, 140, "landed"), flown("b", 250, 240, 260, "exited"), skipped}},
          {"busy 1", 5000, 8600, {flown("c", 80, 100, 90, "not finished"), flown("d", 300, 200, 220, "landed")}}};
}

TEST(StudyTotals, AddUpFromThePerFlightRows) {
  const std::vector<WindowRows> w = two_windows();
  const StudyTotals t = study_totals(w);
  ASSERT_EQ(t.windows.size(), 2u);
  double fs = 0, f1 = 0, f2 = 0, mean = 0;
  int flights = 0, simulated = 0;
  for (const WindowRows& win : w) {
    double wfs = 0, wmean = 0;
    for (const refly::ReflyRow& r : win.rows) {
      ++flights;
      if (!r.simulated) continue;
      ++simulated;
      fs += r.fs_kg;
      f1 += r.f1_kg;
      f2 += r.f2_kg;
      mean += r.mean_kg;
      wfs += r.fs_kg;
      wmean += r.mean_kg;
    }
    const auto& row = t.windows[static_cast<std::size_t>(&win - w.data())];
    EXPECT_EQ(row.label, win.label);
    EXPECT_DOUBLE_EQ(row.totals.fs_kg, wfs);
    EXPECT_DOUBLE_EQ(row.totals.mean_kg, wmean);
  }
  EXPECT_EQ(t.all.flights, flights);
  EXPECT_EQ(t.all.simulated, simulated);
  EXPECT_EQ(t.all.not_flown, 1);
  EXPECT_EQ(t.all.landed, 2);
  EXPECT_EQ(t.all.exited, 1);
  EXPECT_EQ(t.all.not_finished, 1);
  EXPECT_DOUBLE_EQ(t.all.fs_kg, fs);
  EXPECT_DOUBLE_EQ(t.all.f1_kg, f1);
  EXPECT_DOUBLE_EQ(t.all.f2_kg, f2);
  EXPECT_DOUBLE_EQ(t.all.mean_kg, mean);
  EXPECT_DOUBLE_EQ(t.all.fs_kg, t.windows[0].totals.fs_kg + t.windows[1].totals.fs_kg);
  EXPECT_DOUBLE_EQ(t.all.saving_pct, 100 * (1 - fs / mean));
  EXPECT_DOUBLE_EQ(t.all.co2_fs_kg, 3.16 * fs);
  EXPECT_DOUBLE_EQ(t.all.co2_mean_kg, 3.16 * mean);
  EXPECT_NEAR(t.all.co2_saved_kg, 3.16 * (mean - fs), 1e-9);

  const std::string csv = (std::filesystem::temp_directory_path() / "tma_study_totals_test.csv").string();
  write_totals_csv(csv, t);
  std::ifstream in(csv);
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) ++lines;
  EXPECT_EQ(lines, 4);  // header, two windows, all
  std::filesystem::remove(csv);
  std::ostringstream md;
  write_totals_markdown(md, t);
  EXPECT_NE(md.str().find("| **all** |"), std::string::npos) << md.str();
}

TEST(WorstFlights, AreTheLowestSavingsOfTheFlownRows) {
  const std::vector<refly::ReflyRow> rows = two_windows()[0].rows;  // a +23 %, b 0 %, s not flown
  const std::vector<std::size_t> w = worst_rows(rows, 5);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0], 1u);  // b: 250 against 250, 0 %
  EXPECT_EQ(w[1], 0u);  // a: 100 against 130, +23 %
  EXPECT_EQ(worst_rows(rows, 1), std::vector<std::size_t>{1});
  EXPECT_NE(worse_reason(rows[0]).find("did not do worse"), std::string::npos);
}

} // namespace
} // namespace tma::study
