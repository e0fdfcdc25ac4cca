// tma-wind: samples the wind model of a config at given points and times over many
// realisations and writes the u/v components as CSV, so a user can check the statistics
// and plot the field. A per-sample summary (mean, sd, and the sd the model gives) goes to
// stderr.
#include <CLI/CLI.hpp>

#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "adapters/config/wind_config.hpp"
#include "core/model_settings.hpp"
#include "core/wind_field.hpp"
#include "core/wind_grid.hpp"
#include "sample_points.hpp"
#include "wind_sampler.hpp"

namespace {

using namespace tma;
using namespace tma::wind_tool;

struct Options {
  std::string config;
  std::string samples_csv;
  std::vector<std::string> points;
  bool grid_nodes = false;
  std::vector<double> times_s;
  int steps = 0;
  int realisations = 1000;
  std::uint64_t seed = 1;
  double dt_s = 10.0;             // SPEC defaults: the MPC step
  double tma_radius_m = 30000.0;  // SPEC defaults: D_TMA, the default grid's half width
  std::string output = "-";
  bool quiet = false;
};

std::vector<WindPosition> node_positions(const WindGrid& g) {
  std::vector<WindPosition> out;
  for (int iz = 0; iz < g.nz; ++iz)
    for (int iy = 0; iy < g.ny; ++iy)
      for (int ix = 0; ix < g.nx; ++ix)
        out.push_back(WindPosition{wind_grid_coord(g.x0_m, g.dx_m, ix), wind_grid_coord(g.y0_m, g.dy_m, iy),
                                   wind_grid_coord(g.z0_m, g.dz_m, iz)});
  return out;
}

std::vector<WindSample> build_samples(const Options& o, const WindModel& m) {
  if (!o.samples_csv.empty()) {
    if (!o.points.empty() || o.grid_nodes || !o.times_s.empty() || o.steps > 0) {
      throw std::invalid_argument("--samples gives points and times itself: drop --point, --grid-nodes, --times, --steps");
    }
    return read_sample_csv(o.samples_csv, o.dt_s);
  }
  std::vector<WindPosition> pts;
  for (const std::string& p : o.points) pts.push_back(parse_point(p));
  if (o.grid_nodes) {
    if (m.kind != WindKind::Correlated) throw std::invalid_argument("--grid-nodes needs wind.kind: correlated with sigma > 0");
    for (const WindPosition& p : node_positions(m.grid)) pts.push_back(p);
  }
  if (pts.empty()) throw std::invalid_argument("give --samples FILE, --point X,Y,Z or --grid-nodes");
  if (!o.times_s.empty() && o.steps > 0) throw std::invalid_argument("give --times or --steps, not both");
  std::vector<double> times = o.times_s;
  for (int k = 0; k < o.steps; ++k) times.push_back(k * o.dt_s);
  if (times.empty()) times.push_back(0.0);
  return cross_samples(pts, times, o.dt_s);
}

void print_summary(const std::vector<WindSample>& samples, const std::vector<SampleStats>& stats, int n,
                   const WindSettings& settings, const WindModel& m) {
  constexpr std::size_t kMaxRows = 50;
  std::cerr << "sample      t_s        x_m        y_m      z_m   mean_u   sd_u  mean_v   sd_v  model_sd\n";
  for (std::size_t i = 0; i < samples.size() && i < kMaxRows; ++i) {
    const WindSample& s = samples[i];
    std::cerr << std::setw(6) << i << std::fixed << std::setprecision(0) << std::setw(9) << s.t_s << std::setw(11)
              << s.at.x_m << std::setw(11) << s.at.y_m << std::setw(9) << s.at.z_m << std::setprecision(2)
              << std::setw(9) << stats[i].mean_u(n) << std::setw(7) << stats[i].sd_u(n) << std::setw(8)
              << stats[i].mean_v(n) << std::setw(7) << stats[i].sd_v(n) << std::setw(10)
              << model_sd_mps(settings, m, s.at) << "\n";
  }
  if (samples.size() > kMaxRows) std::cerr << "... (" << samples.size() - kMaxRows << " more samples in the CSV)\n";
}

int run(const Options& o) {
  WindSettings settings;
  if (o.config.empty()) {
    std::cerr << "tma-wind: no --config given: the defaults (report's Lymperopoulos-Lygeros parameters, SPEC E9)\n";
  } else {
    settings = config::load_wind_settings(o.config);  // strict: file, key and range in errors
  }
  ModelSettings model;
  model.dt_s = static_cast<real>(o.dt_s);
  model.tma_radius_m = static_cast<real>(o.tma_radius_m);
  const WindField field = [&] {
    try {
      return WindField(settings, model);
    } catch (const std::exception& e) {  // e.g. not positive definite: say which file
      throw std::runtime_error((o.config.empty() ? std::string("defaults") : o.config) + ": " + e.what());
    }
  }();
  const WindModel m = field.view();
  const std::vector<WindSample> samples = build_samples(o, m);

  std::ofstream file;
  if (o.output != "-") {
    file.open(o.output);
    if (!file) throw std::runtime_error(o.output + ": cannot write the file");
  }
  std::ostream& csv = o.output == "-" ? std::cout : file;
  csv << std::setprecision(7);
  const int tenth = o.realisations >= 10 ? o.realisations / 10 : 1;
  auto progress = [&](int done) {
    if (!o.quiet && o.output != "-" && done % tenth == 0) {
      std::cerr << "tma-wind: " << done << " / " << o.realisations << " realisations\n";
    }
  };
  const std::vector<SampleStats> stats = sample_wind(m, samples, o.realisations, o.seed, csv, progress);
  if (!csv) throw std::runtime_error(o.output + ": write failed");
  if (!o.quiet) print_summary(samples, stats, o.realisations, settings, m);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tma-wind: sample the wind model (nominal + Lymperopoulos-Lygeros forecast error) at points "
               "and times over many realisations; CSV of u/v to the output, a summary to stderr"};
  Options o;
  app.add_option("--config", o.config, "wind settings YAML (config/wind/*.yaml, the keys of a scenario's wind: block); defaults if absent")
      ->check(CLI::ExistingFile);
  app.add_option("--samples", o.samples_csv, "CSV with columns x_m,y_m,z_m,t_s")->check(CLI::ExistingFile);
  app.add_option("--point", o.points, "a point x_m,y_m,z_m (repeatable)");
  app.add_flag("--grid-nodes", o.grid_nodes, "sample at every node of the wind grid");
  app.add_option("--times", o.times_s, "times in s for --point/--grid-nodes (whole steps of dt)")->delimiter(',');
  app.add_option("--steps", o.steps, "sample at t = 0, dt, ..., (N-1) dt")->check(CLI::Range(1, 100000));
  app.add_option("--realisations,-n", o.realisations, "number of realisations")->check(CLI::Range(1, 10000000));
  app.add_option("--seed", o.seed, "random seed");
  app.add_option("--dt", o.dt_s, "step in s (the MPC step)")->check(CLI::Range(0.001, 3600.0));
  app.add_option("--tma-radius", o.tma_radius_m, "TMA radius in m (default grid half width)")
      ->check(CLI::Range(1.0, 1e6));
  app.add_option("--output,-o", o.output, "CSV output file, - for stdout");
  app.add_flag("--quiet,-q", o.quiet, "no summary or progress on stderr");
  CLI11_PARSE(app, argc, argv);
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::cerr << "tma-wind: " << e.what() << "\n";
    return 2;
  }
}
