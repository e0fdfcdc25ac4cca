#pragma once
/// @file refly_table.hpp
/// @brief The per-flight table of a re-flown window: each simulated flight's outcome and
/// fuel F_s against the recorded estimates F_1, F_2 and their mean, the saving, where the
/// simulated flight spent more, and the totals with CO2. Every flight of the window is a
/// row: those that did not finish, lost separation or were not flown are shown, not dropped.
#include <ostream>
#include <string>
#include <vector>

#include "adapters/refly/refly_scenario.hpp"
#include "core/plant_result.hpp"

namespace tma::refly {

/// kg of CO2 per kg of jet fuel burned (the report's factor).
constexpr double kCo2PerFuel = 3.16;

struct ReflyRow {
  std::string id, type, model, role, start;
  std::string outcome;           ///< landed, exited, ... after the window's end, not finished, failed: ..., not flown: ...
  bool simulated = false;        ///< false: not flown (skipped), no fuel columns
  bool finished_in_window = false;
  int separation_loss_steps = 0;
  double fs_kg = 0, f1_kg = 0, f2_kg = 0, mean_kg = 0;
  double saving_pct = 0;         ///< 100 (1 - F_s / mean); NaN when mean is 0
  double sim_time_s = 0, recorded_time_s = 0;
  double sim_turn_deg = 0, recorded_turn_deg = 0;
  double release_delay_s = 0;
  double sim_end_z_m = 0, recorded_end_z_m = 0;      ///< at the simulated finish / the recorded segment's end
  double sim_end_tas_mps = 0, recorded_end_tas_mps = 0;
  double level_share = 0;        ///< share of the simulated steps flown level (|climb| < 0.5 deg)
  int recorded_skipped_steps = 0; ///< recorded steps F_1 and F_2 burnt nothing on: not like for like
  std::string where;             ///< where the fuel went, for a flight worse than recorded
};

struct ReflyTotals {
  int flights = 0;               ///< rows
  int simulated = 0;
  int landed = 0, exited = 0;    ///< finished by the window's end
  int finished_after_window = 0; ///< landed or exited in the grace after the window's end
  int not_finished = 0;          ///< still flying when the run stopped
  int failed = 0;                ///< flew into the ground, out of fuel, never released
  int lost_separation = 0;       ///< flights with at least one plant step in a loss
  int not_flown = 0;
  double fs_kg = 0, f1_kg = 0, f2_kg = 0, mean_kg = 0;
  double saving_pct = 0;         ///< 100 (1 - sum F_s / sum mean)
  double co2_fs_kg = 0, co2_mean_kg = 0, co2_saved_kg = 0;
};

struct ReflyTable {
  std::vector<ReflyRow> rows;
  ReflyTotals totals;
};

/// Fuel estimates of one recorded segment.
struct RecordedFuel {
  double f1_kg = 0, f2_kg = 0;
  /// Steps the estimates burnt nothing on (a gap of more than FuelEstimateSettings::max_gap_s
  /// between two recorded points, a bad value): the larger of the two estimates' counts.
  int skipped_steps = 0;
};

/// The saving of one row, %: 100 (1 - fs / mean); NaN when mean is not > 0.
double saving_pct(double fs_kg, double mean_kg);

/// `v` with `precision` decimals, "" when not finite: the tables' number cells.
std::string table_number(double v, int precision);

/// Sums the simulated rows into the totals (F columns, counts, saving, CO2).
ReflyTotals sum_rows(const std::vector<ReflyRow>& rows);

/// The table of a run: `recorded[i]` are the estimates of scenario.flights[i]; `sim` the
/// closed-loop result (matched by id).
ReflyTable make_refly_table(const ReflyScenario& scenario, const SimResult& sim,
                            const std::vector<RecordedFuel>& recorded);

void write_table_csv(const std::string& path, const ReflyTable& table);
void write_table_markdown(std::ostream& out, const ReflyTable& table);

} // namespace tma::refly
