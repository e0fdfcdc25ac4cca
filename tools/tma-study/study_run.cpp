#include "study_run.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "adapters/config/solver_config.hpp"
#include "adapters/traffic/utc_time.hpp"
#include "concurrency_plot.hpp"
#include "core/flight_quality.hpp"
#include "fuel_bars.hpp"
#include "outlier_plan.hpp"
#include "progress_bar.hpp"
#include "study_totals.hpp"
#include "utc_span.hpp"
#include "worst_flights.hpp"

namespace tma::study {
namespace {

namespace fs = std::filesystem;

void write_concurrency_csv(const std::string& path, const refly::ConcurrencySeries& s) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out << "bin_start_utc,bin_start_s,active\n";
  for (std::size_t k = 0; k < s.active.size(); ++k) {
    const double t = s.bin_start_s(static_cast<int>(k));
    out << traffic::format_iso8601_utc(t) << ',' << static_cast<long long>(t) << ',' << s.active[k] << '\n';
  }
}

void write_windows_markdown(std::ostream& out, const std::vector<refly::StudyWindow>& windows) {
  out << "| window | UTC | mean active | peak active | why |\n|---|---|---|---|---|\n";
  for (const refly::StudyWindow& w : windows) {
    char mean[32];
    std::snprintf(mean, sizeof mean, "%.1f", w.mean_active);
    out << "| " << w.label() << " | " << traffic::format_iso8601_utc(w.from_s) << " to "
        << traffic::format_iso8601_utc(w.to_s) << " | " << mean << " | " << w.peak_active << " | " << w.why << " |\n";
  }
}

/// The outlier figure's flights: the worst rows with their recorded and simulated tracks.
std::vector<OutlierFlight> outliers_of(const refly::ReflyRun& run, int n) {
  std::vector<OutlierFlight> out;
  const std::vector<refly::ReflyRow>& rows = run.table.rows;
  for (const std::size_t i : worst_rows(rows, n)) {
    const refly::ReflyRow& r = rows[i];
    OutlierFlight f;
    f.id = r.id;
    f.type = r.type;
    f.role = r.role;
    f.outcome = r.outcome;
    f.fs_kg = r.fs_kg;
    f.mean_kg = r.mean_kg;
    f.saving_pct = r.saving_pct;
    f.reason = worse_reason(r);
    // Simulated rows come first in the table, in the scenario's order (make_refly_table).
    const refly::ReflyFlight& flight = run.scenario.flights.at(i);
    for (const traffic::TrackPoint& p : flight.recorded.points) f.recorded_m.push_back({p.x_m, p.y_m});
    for (const TrajectoryRow& t : rows_of(run.sim.trajectory, run.scenario.scenario.aircraft.at(i).id)) {
      f.simulated_m.push_back({t.state.x_m, t.state.y_m});
    }
    out.push_back(std::move(f));
  }
  return out;
}

void write_outliers_markdown(const std::string& path, const std::vector<OutlierFlight>& flights) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out << "| # | flight | type | role | outcome | F_s kg | mean F kg | saving % | why it did worse |\n"
      << "|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < flights.size(); ++i) {
    const OutlierFlight& f = flights[i];
    char nums[96];
    std::snprintf(nums, sizeof nums, "%.1f | %.1f | %.1f", f.fs_kg, f.mean_kg, f.saving_pct);
    out << "| " << i + 1 << " | " << f.id << " | " << f.type << " | " << f.role << " | " << f.outcome << " | " << nums
        << " | " << f.reason << " |\n";
  }
}

/// Steps a window's closed loop runs at most: the window and the grace, at the profile's step.
int max_steps_of(const refly::ReflyOptions& o, const refly::StudyWindow& w) {
  const double dt_s = o.solver_path.empty() ? 10.0 : config::load_solver_config(o.solver_path).model.dt_s;
  return static_cast<int>(std::ceil((w.to_s - w.from_s) / dt_s - 1e-9) + std::ceil(o.grace_s / dt_s - 1e-9));
}

void draw_window_figures(const WindowRun& w, const std::string& airport, int worst) {
  const refly::ReflyTotals& t = w.run.table.totals;
  const std::string span = traffic::format_iso8601_utc(w.window.from_s).substr(0, 10) + " " +
                           clock_span(w.window.from_s, w.window.to_s) + " UTC";
  char sub[256];
  std::snprintf(sub, sizeof sub, "%d flights (%d flown); F_s %.0f kg against a recorded mean of %.0f kg: saving %.1f %%",
                t.flights, t.simulated, t.fs_kg, t.mean_kg, t.saving_pct);
  render_fuel_bars(w.run.table.rows, airport + " " + w.window.label() + ", " + span + ": fuel per flight", sub,
                   (fs::path(w.dir) / "fuel").string());
  const std::vector<OutlierFlight> outliers = outliers_of(w.run, worst);
  write_outliers_markdown((fs::path(w.dir) / "outliers.md").string(), outliers);
  render_outliers(w.run.scenario.airport, outliers,
                  airport + " " + w.window.label() + ", " + span + ": the " + std::to_string(outliers.size()) +
                      " flights with the lowest saving",
                  "recorded track dashed, simulated solid; arrivals on " + w.run.scenario.airport.arrival_runway +
                      ", departures from " + w.run.scenario.airport.departure_runway,
                  (fs::path(w.dir) / "outliers").string());
}

std::string window_result(const WindowRun& w) {
  if (!w.flown) return "not flown: " + w.error;
  const refly::ReflyTotals& t = w.run.table.totals;
  char s[256];
  std::snprintf(s, sizeof s, "%d flights, %d flown, %d finished in the window, saving %.1f %%, %d lost separation",
                t.flights, t.simulated, t.landed + t.exited, t.saving_pct, t.lost_separation);
  return s;
}

} // namespace

StudyResult run_study(const StudyOptions& o, std::ostream& out) {
  const auto start = std::chrono::steady_clock::now();
  StudyResult result;
  const refly::ReflyInput input = refly::load_refly_input(o.refly);
  const std::vector<traffic::TmaPassage>& passages = input.traffic.passages;
  if (passages.empty()) {
    throw std::runtime_error(o.refly.dataset.path.string() + ": no flight entered the " +
                             std::to_string(input.airport.tma_radius_m / 1000) + " km TMA of " + input.airport.name);
  }
  const double day_from = o.day_from_s.value_or(refly::busiest_day_start_s(passages));
  const double day_to = o.day_to_s.value_or(day_from + 86400);
  result.series = refly::concurrency(passages, day_from, day_to);
  refly::WindowChoiceSettings choice = o.choice;
  choice.quiet_count = (o.windows + 1) / 2;
  choice.busy_count = o.windows / 2;
  std::vector<refly::StudyWindow> windows = refly::choose_windows(result.series, choice);
  if (windows.size() > static_cast<std::size_t>(o.windows)) windows.resize(static_cast<std::size_t>(o.windows));

  fs::create_directories(o.out_dir);
  const fs::path dir(o.out_dir);
  write_concurrency_csv((dir / "concurrency.csv").string(), result.series);
  render_concurrency(result.series, windows, choice.quiet_below,
                     input.airport.name + ": aircraft active in the " +
                         std::to_string(static_cast<int>(input.airport.tma_radius_m / 1000)) + " km TMA, " +
                         span_text(day_from, day_to),
                     (dir / "concurrency").string());
  {
    std::ofstream md(dir / "windows.md");
    write_windows_markdown(md, windows);
  }
  out << input.airport.name << ": " << passages.size() << " flights in the TMA, day "
      << traffic::format_iso8601_utc(day_from) << " to " << traffic::format_iso8601_utc(day_to) << "; "
      << windows.size() << " windows chosen from the concurrency per minute:\n";
  for (const refly::StudyWindow& w : windows) out << "  " << w.label() << ": " << w.why << "\n";
  out << std::flush;

  ProgressBar bar(out, o.progress_bar, static_cast<int>(windows.size()));
  std::vector<WindowRows> rows;
  for (std::size_t k = 0; k < windows.size(); ++k) {
    WindowRun w;
    w.window = windows[k];
    w.dir = (dir / (std::string(refly::to_string(w.window.kind)) + "-" + std::to_string(w.window.rank))).string();
    refly::ReflyOptions ro = o.refly;
    ro.from_s = w.window.from_s;
    ro.to_s = w.window.to_s;
    ro.out_dir = w.dir;
    ro.on_step = [&bar](const StepLog& l) { bar.step(l); };
    const std::size_t active = refly::passages_in_window(passages, ro.from_s, ro.to_s).size();
    bar.begin_window(static_cast<int>(k) + 1, w.window.label(), static_cast<int>(active), max_steps_of(ro, w.window));
    try {
      w.run = refly::run_refly(ro, input, nullptr);
      refly::write_refly_files(ro, w.run);
      w.flown = true;
      draw_window_figures(w, input.airport.name, o.worst_flights);
      rows.push_back({w.window.label(), w.window.from_s, w.window.to_s, w.run.table.rows});
    } catch (const std::exception& e) {
      w.error = e.what();
    }
    bar.end_window(window_result(w));
    result.windows.push_back(std::move(w));
  }

  const StudyTotals totals = study_totals(rows);
  write_totals_csv((dir / "totals.csv").string(), totals);
  {
    std::ofstream md(dir / "totals.md");
    write_totals_markdown(md, totals);
  }
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  {
    std::ofstream md(dir / "summary.md");
    md << "# Fuel study: " << input.airport.name << " " << traffic::format_iso8601_utc(day_from).substr(0, 10)
       << "\n\n## Windows\n\n";
    write_windows_markdown(md, windows);
    md << "\n## Totals\n\n";
    write_totals_markdown(md, totals);
    md << "\n## Per window\n\n";
    for (const WindowRun& w : result.windows) {
      md << "- " << w.window.label() << ": " << window_result(w);
      if (w.flown) md << " (" << w.dir << "/table.md, fuel.png, outliers.png, outliers.md)";
      md << "\n";
    }
  }

  out << "\n";
  write_totals_markdown(out, totals);
  for (const WindowRun& w : result.windows) {
    if (!w.flown) out << w.window.label() << " not flown: " << w.error << "\n";
  }
  char wall[64];
  std::snprintf(wall, sizeof wall, "%.0f s", result.wall_s);
  out << "\nwrote " << (dir / "summary.md").string() << ", totals.csv/.md, windows.md, concurrency.csv/.png/.svg and "
      << "per window table.csv/.md, fuel.png/.svg, outliers.png/.svg/.md under " << dir.string() << " in " << wall
      << "\n";
  return result;
}

} // namespace tma::study
