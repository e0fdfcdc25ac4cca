/// tma-plot: renders a tma-sim run (results.json, trajectory.csv) with its scenario and
/// airport as pictures: plan view and height / airspeed profiles, each as PNG and SVG.
#include <CLI/CLI.hpp>

#include <iostream>

#include "plot_run.hpp"

int main(int argc, char** argv) {
  CLI::App app{"tma-plot: plan view and height/airspeed profiles of a tma-sim run, as PNG and SVG"};
  tma::plot::PlotOptions o;
  app.add_option("scenario", o.input.scenario, "the scenario YAML the run flew (it names the airport)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--solver", o.input.solver, "solver profile YAML the run used (default: the scenario's, as tma-sim)")
      ->check(CLI::ExistingFile);
  app.add_option("--run", o.input.run_dir, "the run's folder: the --out folder tma-sim wrote (its default too)")
      ->capture_default_str();
  app.add_option("--trajectory", o.input.trajectory, "trajectory CSV (default: <run>/trajectory.csv)");
  app.add_option("--results", o.input.results, "results JSON (default: <run>/results.json)");
  app.add_option("--out-dir", o.out_dir, "folder for plan.png, plan.svg, profile.png, profile.svg (default: --run)");
  app.add_option("--plan-width", o.plan_width_px, "plan view width in px")->check(CLI::Range(400, 10000))->capture_default_str();
  app.add_option("--plan-height", o.plan_height_px, "plan view height in px")->check(CLI::Range(300, 10000))->capture_default_str();
  app.add_option("--profile-width", o.profile_width_px, "profile width in px")->check(CLI::Range(400, 10000))->capture_default_str();
  app.add_option("--profile-height", o.profile_height_px, "profile height in px")->check(CLI::Range(300, 10000))->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  return tma::plot::run_plot(o, std::cout, std::cerr);
}
