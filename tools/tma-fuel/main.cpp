/// tma-fuel: for a recorded data set, an airport, a TMA radius and a time window, the fuel
/// of each flight's TMA passage by the report's estimates 1 and 2 and by estimate 3 (whole
/// track), with estimate 1's wind and the steps each estimate rejected, and the totals.
/// Masses: SPEC's rule (departures at MTOW, arrivals at MTOW less 80 % of the fuel capacity).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>
#include <vector>

#include "adapters/performance/performance_catalog.hpp"
#include "adapters/traffic/core_conversion.hpp"
#include "adapters/traffic/recorded_traffic.hpp"
#include "adapters/traffic/resample.hpp"
#include "core/entry_states.hpp"
#include "core/fuel_estimate_1.hpp"
#include "core/fuel_estimate_2.hpp"
#include "core/fuel_estimate_3.hpp"
#include "fuel_options.hpp"

namespace {

using namespace tma;

struct Row {
  std::string flight, type, model_type, role;
  std::size_t samples = 0;
  double mass_kg = 0, f1_kg = 0, f2_kg = 0, f3_kg = 0, wind_rms_mps = 0;
  int rejected1 = 0, rejected2 = 0, rejected3 = 0;
  /// Steps of estimates 1 and 2 whose required thrust was above the model's maximum: there
  /// the estimate counts the maximum's fuel, less than the flight flown took (a recorded
  /// climb steeper than the model's full thrust gives at the assumed mass).
  int above_max1 = 0, above_max2 = 0;
  std::size_t steps1 = 0, steps2 = 0;
};

double median_interval_s(const std::vector<RecordedSample>& s) {
  std::vector<double> d;
  for (std::size_t k = 0; k + 1 < s.size(); ++k) d.push_back(s[k + 1].time_s - s[k].time_s);
  if (d.empty()) return 0;
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

int run(const tools::FuelOptions& o) {
  const tools::DatasetOptions& d = o.data;
  const traffic::RecordedTraffic traffic =
      traffic::load_recorded_traffic(d.dataset, d.runways_csv, d.airport, d.cleaning);
  performance::PerformanceCatalog catalog(o.openap_dir);
  std::vector<Row> rows;
  for (const traffic::TmaPassage& p : traffic.passages) {
    if (!traffic::in_window(p, d.window, o.select)) continue;
    const traffic::Track track =
        o.interval_s > 0 ? traffic::resample(p.track, traffic::ResampleSettings{o.interval_s, 300}) : p.track;
    const std::vector<RecordedSample> samples = traffic::to_recorded_samples(track);
    const performance::TypeResolution type = catalog.resolve(track.icao_type);
    const PerformanceParams& perf = catalog.table().at(static_cast<std::size_t>(type.index));
    Row r;
    r.flight = track.flight_id;
    r.type = track.icao_type.empty() ? "-" : track.icao_type;
    r.model_type = type.model_type + (type.surrogate ? "*" : "");
    r.role = traffic::to_string(track.role);
    r.samples = samples.size();
    r.mass_kg = track.role == traffic::TrackRole::Departure ? perf.mtow_kg : arrival_mass_kg(perf);
    const real m1 = static_cast<real>(r.mass_kg);
    const FuelEstimate e1 = fuel_estimate_1(perf, samples, m1);
    const FuelEstimate e2 = fuel_estimate_2(perf, samples, m1);
    FuelEstimate3Settings s3;
    s3.smoothing_half_window_s =
        o.smoothing_half_window_s >= 0 ? o.smoothing_half_window_s : 2 * median_interval_s(samples);
    const FuelEstimate e3 = fuel_estimate_3(perf, samples, m1, s3);
    r.f1_kg = e1.fuel_kg;
    r.f2_kg = e2.fuel_kg;
    r.f3_kg = e3.fuel_kg;
    double w2 = 0;
    for (const FuelEstimateStep& s : e1.steps) w2 += s.wind.u_mps * s.wind.u_mps + s.wind.v_mps * s.wind.v_mps;
    r.wind_rms_mps = e1.steps.empty() ? 0 : std::sqrt(w2 / e1.steps.size());
    r.rejected1 = e1.rejected_steps;
    r.rejected2 = e2.rejected_steps;
    r.rejected3 = e3.rejected_steps;
    r.above_max1 = e1.above_max;
    r.above_max2 = e2.above_max;
    r.steps1 = e1.steps.size();
    r.steps2 = e2.steps.size();
    rows.push_back(r);
  }

  std::printf("%-38s %-5s %-6s %-9s %5s %8s %8s %8s %8s %7s %-14s %s\n", "flight", "type", "model", "role", "pts",
              "mass kg", "F1 kg", "F2 kg", "F3 kg", "F1 |w|", "rejected 1/2/3", "above max thrust 1/2");
  double t1 = 0, t2 = 0, t3 = 0;
  for (const Row& r : rows) {
    std::printf("%-38s %-5s %-6s %-9s %5zu %8.0f %8.1f %8.1f %8.1f %5.1f m/s %-14s %d/%zu, %d/%zu\n",
                r.flight.c_str(), r.type.c_str(), r.model_type.c_str(), r.role.c_str(), r.samples, r.mass_kg,
                r.f1_kg, r.f2_kg, r.f3_kg, r.wind_rms_mps,
                (std::to_string(r.rejected1) + "/" + std::to_string(r.rejected2) + "/" + std::to_string(r.rejected3)).c_str(),
                r.above_max1, r.steps1, r.above_max2, r.steps2);
    t1 += r.f1_kg;
    t2 += r.f2_kg;
    t3 += r.f3_kg;
  }
  std::printf("%zu flights in the %.0f km TMA of %s (* surrogate performance; %s sampling)\n", rows.size(),
              d.airport.tma_radius_m / 1000.0, traffic.airport.name.c_str(),
              o.interval_s > 0 ? (std::to_string(static_cast<int>(o.interval_s)) + " s").c_str() : "recorded");
  std::printf("total F1 %.0f kg, F2 %.0f kg, F3 %.0f kg, mean of F1 and F2 %.0f kg\n", t1, t2, t3, 0.5 * (t1 + t2));
  // Which model each type flown got (issue 16): own data, the default fuel row, a borrowed
  // drag polar, or a surrogate of another type.
  std::map<std::string, std::string> models;
  for (const Row& r : rows) {
    if (r.type != "-") models.emplace(r.type, catalog.model_of(r.type).summary());
  }
  for (const auto& [type, model] : models) std::printf("  %-5s %s\n", type.c_str(), model.c_str());
  std::printf("rejected while reading: %s\nrejected while cleaning: %s\n", traffic.read_rejections.summary().c_str(),
              traffic.cleaning_rejections.summary().c_str());

  if (!o.csv_out.empty()) {
    std::ofstream out(o.csv_out);
    if (!out) throw std::runtime_error(o.csv_out.string() + ": cannot write");
    out << "flight_id,icao_type,model_type,role,samples,start_mass_kg,f1_kg,f2_kg,f3_kg,f1_wind_rms_mps,"
           "rejected_f1,rejected_f2,rejected_f3,f1_above_max_steps,f1_steps,f2_above_max_steps,f2_steps\n";
    for (const Row& r : rows) {
      out << r.flight << ',' << r.type << ',' << r.model_type << ',' << r.role << ',' << r.samples << ',' << r.mass_kg
          << ',' << r.f1_kg << ',' << r.f2_kg << ',' << r.f3_kg << ',' << r.wind_rms_mps << ',' << r.rejected1 << ','
          << r.rejected2 << ',' << r.rejected3 << ',' << r.above_max1 << ',' << r.steps1 << ',' << r.above_max2 << ','
          << r.steps2 << '\n';
    }
    std::printf("wrote %s\n", o.csv_out.string().c_str());
  }
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  int exit_code = 0;
  const auto options = tma::tools::parse_fuel_options(argc, argv, exit_code);
  if (!options) return exit_code;
  try {
    return run(*options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tma-fuel: %s\n", e.what());
    return 1;
  }
}
