#include "refly_cli.hpp"

#include "solver_cli.hpp"

namespace tma::refly {

ReflyCli::ReflyCli(CLI::App& app, ReflyOptions& o) : o_(o) {
  app.add_option("--format", format_, "data set format: sfo-swim, csv, json-records")->capture_default_str();
  app.add_option("--data", o.dataset.path, "SWIM folder, or the CSV / JSON records file")->required();
  app.add_option("--airport", o.airport_path, "airport file (config/airports/*.yaml): frame, TMA, runways")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--solver", o.solver_path, "solver profile YAML (config/solver/*.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--openap", o.openap_dir, "OpenAP data folder (real types; without it every type flies the A320)");
  app.add_option("--out", o.out_dir, "output folder")->capture_default_str();
  app.add_option("--radius-km", o.radius_km, "TMA radius, km (default the airport file's)")->check(CLI::Range(5.0, 200.0));
  app.add_option("--arrival-runway", o.arrival_runway, "arrival runway (default the window's most used)");
  app.add_option("--departure-runway", o.departure_runway, "departure runway (default the window's most used)");
  app.add_option("--grace", o.grace_s, "seconds flown after a window's end for flights still in the air")
      ->check(CLI::Range(0.0, 36000.0))
      ->capture_default_str();
  app.add_flag("--whole-passage", o.whole_passage,
               "estimate arrivals' recorded fuel to the end of the track (default: to the landing gate, where the "
               "simulator lands them)");
  app.add_flag("--spec-departure-targets", o.spec_departure_targets,
               "departures aim at SPEC's 10,000 m and 128.6 m/s (default: the height and speed their recording left "
               "the TMA with)");
  app.add_option("--wind", o.wind_yaml, "the scenario's wind block (YAML flow), e.g. \"{kind: iid, iid_sigma_mps: 2}\"")
      ->capture_default_str();
  tools::add_solver_overrides(app, o.solver);
  app.add_option("--plant-seed", o.plant_seed, "plant wind seed (default 2)");
  app.add_option("--wind-u", o.cleaning.wind_u_mps, "cleaning: nominal wind towards east, m/s (for TAS)");
  app.add_option("--wind-v", o.cleaning.wind_v_mps, "cleaning: nominal wind towards north, m/s (for TAS)");
}

std::string ReflyCli::finish() {
  const auto fmt = traffic::parse_dataset_format(format_);
  if (!fmt) return "--format '" + format_ + "' is not one of sfo-swim, csv, json-records";
  o_.dataset.format = *fmt;
  return {};
}

} // namespace tma::refly
