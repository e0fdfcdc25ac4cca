#include "study_totals.hpp"

#include <fstream>
#include <stdexcept>

#include "adapters/traffic/utc_time.hpp"
#include "utc_span.hpp"

namespace tma::study {
namespace {

std::string num(double v, int precision) { return refly::table_number(v, precision); }

void csv_row(std::ostream& out, const std::string& label, const std::string& from, const std::string& to,
             const refly::ReflyTotals& t) {
  out << '"' << label << "\"," << from << ',' << to << ',' << t.flights << ',' << t.simulated << ',' << t.landed << ','
      << t.exited << ',' << t.finished_after_window << ',' << t.not_finished << ',' << t.failed << ','
      << t.lost_separation << ',' << t.not_flown << ',' << num(t.fs_kg, 3) << ',' << num(t.f1_kg, 3) << ','
      << num(t.f2_kg, 3) << ',' << num(t.mean_kg, 3) << ',' << num(t.saving_pct, 3) << ',' << num(t.co2_fs_kg, 3)
      << ',' << num(t.co2_mean_kg, 3) << ',' << num(t.co2_saved_kg, 3) << '\n';
}

void md_row(std::ostream& out, const std::string& label, const std::string& span, const refly::ReflyTotals& t,
            bool bold) {
  const std::string b = bold ? "**" : "";
  out << "| " << b << label << b << " | " << span << " | " << t.flights << " | " << t.simulated << " | "
      << t.landed + t.exited << " | " << t.finished_after_window << " | " << t.not_finished + t.failed << " | "
      << t.lost_separation << " | " << b << num(t.fs_kg, 0) << b << " | " << num(t.f1_kg, 0) << " | "
      << num(t.f2_kg, 0) << " | " << b << num(t.mean_kg, 0) << b << " | " << b << num(t.saving_pct, 1) << b << " | "
      << num(t.co2_fs_kg, 0) << " | " << num(t.co2_mean_kg, 0) << " | " << num(t.co2_saved_kg, 0) << " |\n";
}

} // namespace

StudyTotals study_totals(const std::vector<WindowRows>& windows) {
  StudyTotals t;
  std::vector<refly::ReflyRow> all;
  for (const WindowRows& w : windows) {
    t.windows.push_back({w.label, w.from_s, w.to_s, refly::sum_rows(w.rows)});
    all.insert(all.end(), w.rows.begin(), w.rows.end());
  }
  t.all = refly::sum_rows(all);
  return t;
}

void write_totals_csv(const std::string& path, const StudyTotals& t) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out << "window,from_utc,to_utc,flights,flown,landed,exited,finished_after_window,not_finished,failed,"
         "lost_separation,not_flown,fs_kg,f1_kg,f2_kg,mean_f1_f2_kg,saving_pct,co2_fs_kg,co2_mean_kg,co2_saved_kg\n";
  for (const TotalsRow& w : t.windows) {
    csv_row(out, w.label, traffic::format_iso8601_utc(w.from_s), traffic::format_iso8601_utc(w.to_s), w.totals);
  }
  csv_row(out, "all", "", "", t.all);
}

void write_totals_markdown(std::ostream& out, const StudyTotals& t) {
  out << "| window | UTC | flights | flown | finished in window | finished after | not finished or failed | "
         "lost separation | F_s kg | F_1 kg | F_2 kg | mean F kg | saving % | CO2 F_s kg | CO2 mean kg | CO2 saved kg |\n";
  out << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const TotalsRow& w : t.windows) md_row(out, w.label, clock_span(w.from_s, w.to_s), w.totals, false);
  md_row(out, "all", "", t.all, true);
  out << "\nCO2 at " << refly::kCo2PerFuel << " kg per kg of fuel; saving = 1 - F_s / mean(F_1, F_2) over the flown "
      << "flights; " << t.all.not_flown << " flights were not flown (shown in their window's table).\n";
}

} // namespace tma::study
