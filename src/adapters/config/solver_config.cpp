#include "solver_config.hpp"

#include <stdexcept>

#include "core/constants.hpp"

namespace tma::config {

namespace {

/// `field` from `key` when present (in [min, max]); left as it is (the default) otherwise.
void read_real(ConfigNode& n, const std::string& key, real& field, double min, double max) {
  field = static_cast<real>(n.number(key, field, min, max));
}

/// A length given in `unit_m` units in the file (NM, ft), kept in metres.
void read_in_units(ConfigNode& n, const std::string& key, real& field_m, real unit_m, double min, double max) {
  field_m = static_cast<real>(n.number(key, field_m / unit_m, min, max)) * unit_m;
}

/// An angle given in degrees in the file, kept in radians.
void read_deg(ConfigNode& n, const std::string& key, real& field_rad, double min_deg, double max_deg) {
  field_rad = static_cast<real>(n.number(key, field_rad * kRadToDeg, min_deg, max_deg)) * kDegToRad;
}

void read_envelope(ConfigNode n, EnvelopeLimits& e) {
  read_real(n, "altitude_min_m", e.z_min_m, 0, 5000);
  read_real(n, "altitude_max_m", e.z_max_m, 1000, 20000);
  read_deg(n, "climb_min_deg", e.climb_min_rad, -15, 0);
  read_deg(n, "climb_max_deg", e.climb_max_rad, 0, 20);
  read_deg(n, "bank_max_deg", e.bank_max_rad, 1, 45);
  read_real(n, "tas_min_mps", e.tas_min_mps, 30, 150);
  read_real(n, "tas_max_mps", e.tas_max_mps, 80, 320);
  e.low_altitude_speed_limit = n.boolean("speed_limit_250kt_below_10000ft", e.low_altitude_speed_limit);
  read_deg(n, "arrival_climb_max_deg", e.arrival_climb_max_rad, 0, 20);
  read_deg(n, "departure_climb_min_deg", e.departure_climb_min_rad, -15, 0);
  read_deg(n, "climb_change_max_deg", e.climb_change_max_rad, 0, 20);
  read_deg(n, "bank_change_max_deg", e.bank_change_max_rad, 0, 90);
  read_real(n, "throttle_change_max", e.throttle_change_max, 0, 1);
  read_real(n, "arrival_speed_brake_max", e.arrival_speed_brake_max, 0, 1);
  n.finish();
  if (e.z_min_m >= e.z_max_m) throw ConfigError(n.file(), n.key_path("altitude_min_m"), "must be below altitude_max_m");
  if (e.tas_min_mps >= e.tas_max_mps) throw ConfigError(n.file(), n.key_path("tas_min_mps"), "must be below tas_max_mps");
}

void read_separation(ConfigNode n, SeparationMinima& s) {
  read_in_units(n, "horizontal_nm", s.horizontal_m, kNmToM, 0.5, 20);
  read_in_units(n, "vertical_ft", s.vertical_m, kFtToM, 100, 5000);
  read_in_units(n, "planning_buffer_nm", s.planning_buffer_m, kNmToM, 0, 5);
  s.cull_distant_pairs = n.boolean("cull_distant_pairs", s.cull_distant_pairs);
  n.finish();
}

void read_landing(ConfigNode n, LandingEnvelope& l) {
  read_real(n, "radius_m", l.radius_m, 1000, 50000);
  read_deg(n, "cone_deg", l.cone_rad, 1, 45);
  read_deg(n, "glide_deg", l.glide_rad, 1, 6);
  read_deg(n, "glide_tolerance_deg", l.glide_tol_rad, 0.1, 3);
  read_real(n, "tas_max_mps", l.tas_max_mps, 50, 150);
  n.finish();
}

void read_approach(ConfigNode n, ApproachConfigSettings& a) {
  read_real(n, "within_m", a.distance_m, 0, 60000);
  read_real(n, "tas_below_mps", a.tas_below_mps, 0, 200);
  read_real(n, "gear_below_m", a.gear_below_m, 0, 3000);
  n.finish();
}

void check_sum_one(const ConfigNode& n, const std::string& key, double sum) {
  if (sum < 0.999 || sum > 1.001) {
    throw ConfigError(n.file(), n.key_path(key), "weights must sum to 1 (they sum to " + std::to_string(sum) + ")");
  }
}

void read_weights(ConfigNode n, DepartureWeights& d, ArrivalWeights& a) {
  ConfigNode dn = n.child("departure");
  read_real(dn, "bearing", d.bearing, 0, 1);
  read_real(dn, "fuel", d.fuel, 0, 1);
  read_real(dn, "altitude", d.altitude, 0, 1);
  read_real(dn, "speed", d.speed, 0, 1);
  read_real(dn, "progress", d.progress, 0, 1);
  read_real(dn, "smoothness", d.smoothness, 0, 1);
  dn.finish();
  check_sum_one(n, "departure", d.bearing + d.fuel + d.altitude + d.speed + d.progress + d.smoothness);
  ConfigNode an = n.child("arrival");
  read_real(an, "heading", a.heading, 0, 1);
  read_real(an, "descent", a.descent, 0, 1);
  read_real(an, "fuel", a.fuel, 0, 1);
  read_real(an, "approach_speed", a.speed, 0, 1);
  read_real(an, "progress", a.progress, 0, 1);
  read_real(an, "smoothness", a.smoothness, 0, 1);
  an.finish();
  check_sum_one(n, "arrival", a.heading + a.descent + a.fuel + a.speed + a.progress + a.smoothness);
  n.finish();
}

void read_approach_speed(ConfigNode n, ApproachSpeedProfile& p) {
  read_real(n, "entry_tas_mps", p.entry_tas_mps, 60, 200);
  read_real(n, "gate_tas_mps", p.gate_tas_mps, 50, 150);
  read_real(n, "ramp_m", p.ramp_m, 1000, 100000);
  n.finish();
}

void read_flow_field(ConfigNode n, FlowFieldSettings& f) {
  const std::string kind = n.text("kind", f.kind == FlowKind::Intercept ? "intercept" : "circles", {"circles", "intercept"});
  f.kind = kind == "intercept" ? FlowKind::Intercept : FlowKind::Circles;
  read_real(n, "max_radius_m", f.max_radius_m, 0, 200000);
  read_deg(n, "capture_cone_deg", f.capture_cone_rad, 1, 30);
  read_real(n, "capture_gain", f.capture_gain, 1, 10);
  read_deg(n, "capture_max_deg", f.capture_max_rad, 5, 45);
  read_real(n, "join_distance_m", f.join_distance_m, 2000, 60000);
  read_real(n, "turn_radius_m", f.turn_radius_m, 500, 20000);
  read_real(n, "stretch_max_m", f.stretch_max_m, 0, 100000);
  read_real(n, "stretch_step_m", f.stretch_step_m, 100, 10000);
  read_real(n, "stretch_tolerance_m", f.stretch_tolerance_m, 0, 3000);
  read_real(n, "corridor_halfwidth_m", f.corridor_halfwidth_m, 100, 5000);
  n.finish();
}

void read_profile(ConfigNode n, ReferenceProfileSettings& p) {
  p.enabled = n.boolean("enabled", p.enabled);
  read_deg(n, "angle_scale_deg", p.angle_scale_rad, 0.1, 20);
  read_real(n, "decel_margin", p.decel_margin, 1, 3);
  read_real(n, "recovery_below_m", p.recovery_below_m, 0, 5000);
  read_real(n, "error_distance_max_m", p.error_distance_max_m, 0, 200000);
  read_real(n, "descent_fraction", p.descent_fraction, 0.3, 1);
  n.finish();
}

void read_departure_fuel(ConfigNode n, DepartureFuelSettings& d) {
  d.net_of_energy = n.boolean("net_of_energy", d.net_of_energy);
  n.finish();
}

void read_smoothness(ConfigNode n, SmoothnessScales& s) {
  read_real(n, "throttle", s.throttle, 0.01, 1);
  read_deg(n, "bank_deg", s.bank_rad, 0.1, 50);
  read_deg(n, "climb_deg", s.climb_rad, 0.05, 16);
  n.finish();
}

void read_scales(ConfigNode n, CostScales& s) {
  read_real(n, "speed_mps", s.speed_mps, 1, 200);
  read_deg(n, "descent_deg", s.descent_rad, 0.5, 45);
  read_deg(n, "heading_deg", s.heading_rad, 1, 180);
  n.finish();
}

void read_sequencing(ConfigNode n, SequencingSettings& s) {
  s.enabled = n.boolean("enabled", s.enabled);
  read_in_units(n, "radar_minimum_nm", s.radar_minimum_m, 1852.0f, 2, 10);
  read_real(n, "spacing_buffer", s.spacing_buffer, 1, 2);
  read_real(n, "runway_occupancy_s", s.runway_occupancy_s, 0, 300);
  read_real(n, "freeze_s", s.freeze_s, 0, 3600);
  read_real(n, "resequence_margin_s", s.resequence_margin_s, 0, 600);
  read_real(n, "missed_slot_s", s.missed_slot_s, 10, 3600);
  read_real(n, "low_fuel_reserve_min", s.low_fuel_reserve_min, 0, 120);
  n.finish();
}

/// The sequence's delays are flown as stretched paths.
bool sequencing_possible(const ModelSettings& m) {
  return m.flow.kind == FlowKind::Intercept && m.flow.stretch_max_m > 0.0f && m.profile.enabled;
}
const char* const kSequencingNeeds =
    "needs the intercept flow field with path stretching (model.flow_field.kind intercept, stretch_max_m > 0) "
    "and the reference profile (model.reference_profile.enabled): the sequence's delays are flown as stretched paths";

}  // namespace

SolverConfig read_solver_config(ConfigNode& node) {
  SolverConfig c;
  c.name = node.text("name", c.name);
  c.backend = node.text("backend", c.backend, {"auto", "cpu", "cuda"});
  c.cuda_device = static_cast<int>(node.integer("cuda_device", 0, 0, 63));
  c.cuda_block_size = static_cast<int>(node.integer("cuda_block_size", c.cuda_block_size, 32, 1024));
  if (c.cuda_block_size % 32 != 0) {
    throw ConfigError(node.file(), node.key_path("cuda_block_size"), "must be a multiple of 32 in [32, 1024]");
  }
  c.cuda_disturbances = node.text("cuda_disturbances", c.cuda_disturbances, {"philox", "xorwow"});

  ConfigNode smc = node.child("smc");
  c.smc.particles = static_cast<int>(smc.integer("particles", c.smc.particles, 2, 1 << 22));
  c.smc.iterations = static_cast<int>(smc.integer("iterations", c.smc.iterations, 1, 10000));
  c.smc.seed = static_cast<std::uint64_t>(smc.integer("seed", static_cast<long long>(c.smc.seed), 0, 1LL << 62));
  c.smc.threads = static_cast<int>(smc.integer("threads", c.smc.threads, 0, 1024));
  c.smc.warm_start = smc.boolean("warm_start", c.smc.warm_start);
  c.smc.warm_start_fraction = smc.number("warm_start_fraction", c.smc.warm_start_fraction, 0, 1);
  c.smc.hold_initial_controls = smc.boolean("hold_initial_controls", c.smc.hold_initial_controls);
  c.smc.infeasible_survival_gain = smc.number("infeasible_survival_gain", c.smc.infeasible_survival_gain, 0, 20);
  c.smc.final_selection =
      smc.text("final_selection",
               c.smc.final_selection == FinalSelection::BestOfIterations ? "best_of_iterations" : "last_iteration",
               {"last_iteration", "best_of_iterations"}) == "best_of_iterations"
          ? FinalSelection::BestOfIterations
          : FinalSelection::LastIteration;
  c.smc.incumbent_min_samples =
      static_cast<int>(smc.integer("incumbent_min_samples", c.smc.incumbent_min_samples, 1, 65535));
  c.smc.final_selection_samples =
      static_cast<int>(smc.integer("final_selection_samples", c.smc.final_selection_samples, 1, 65535));
  c.smc.stop_after_stalled_iterations = static_cast<int>(
      smc.integer("stop_after_stalled_iterations", c.smc.stop_after_stalled_iterations, 0, 10000));
  ConfigNode sch = smc.child("schedule");
  c.smc.schedule.base = sch.number("base", c.smc.schedule.base, 1, 1000);
  c.smc.schedule.scale = sch.number("scale", c.smc.schedule.scale, 0, 1000);
  c.smc.schedule.rate = sch.number("rate", c.smc.schedule.rate, 0, 1);
  sch.finish();
  ConfigNode per = smc.child("perturbation");
  read_real(per, "throttle", c.smc.perturbation.throttle, 0, 1);
  read_deg(per, "bank_deg", c.smc.perturbation.bank_rad, 0, 20);
  read_deg(per, "climb_deg", c.smc.perturbation.climb_rad, 0, 10);
  per.finish();
  smc.finish();
  if (!(c.smc.schedule.samples_exact(c.smc.iterations) <= 65535.0)) {
    throw ConfigError(node.file(), node.key_path("smc.schedule"), "SampleSchedule(J_max) exceeds 65,535 samples");
  }

  ConfigNode mpc = node.child("mpc");
  c.model.horizon = static_cast<int>(mpc.integer("horizon", c.model.horizon, 1, kMaxHorizon));
  read_real(mpc, "dt_s", c.model.dt_s, 1, 120);
  mpc.finish();

  ConfigNode model = node.child("model");
  read_envelope(model.child("envelope"), c.model.envelope);
  read_separation(model.child("separation"), c.model.separation);
  read_landing(model.child("landing"), c.model.landing);
  read_flow_field(model.child("flow_field"), c.model.flow);
  read_approach(model.child("approach_configuration"), c.model.approach);
  read_weights(model.child("weights"), c.model.departure_weights, c.model.arrival_weights);
  read_approach_speed(model.child("approach_speed"), c.model.approach_speed);
  read_scales(model.child("scales"), c.model.scales);
  read_profile(model.child("reference_profile"), c.model.profile);
  read_departure_fuel(model.child("departure_fuel"), c.model.departure_fuel);
  read_smoothness(model.child("smoothness_scales"), c.model.smoothness);
  model.finish();
  read_sequencing(node.child("sequencing"), c.sequencing);
  if (c.sequencing.enabled && !sequencing_possible(c.model)) {
    throw ConfigError(node.file(), node.key_path("sequencing.enabled"), kSequencingNeeds);
  }
  if (c.model.flow.kind == FlowKind::Intercept && c.model.flow.join_distance_m <= c.model.landing.radius_m) {
    throw ConfigError(node.file(), node.key_path("model.flow_field.join_distance_m"),
                      "must be beyond the landing gate (model.landing.radius_m)");
  }
  node.finish();
  return c;
}

SolverConfig load_solver_config(const std::string& path) {
  ConfigNode root = ConfigNode::load_file(path);
  return read_solver_config(root);
}

BackendRequest backend_request(const SolverConfig& solver) {
  BackendRequest request;
  request.kind = solver.backend;
  request.cuda_device = solver.cuda_device;
  request.cuda_block_size = solver.cuda_block_size;
  request.cuda_xorwow = solver.cuda_disturbances == "xorwow";
  request.cpu_threads = solver.smc.threads;
  return request;
}

void apply_solver_overrides(const SolverOverrides& o, SolverConfig& s) {
  if (o.seed) s.smc.seed = *o.seed;
  if (o.particles) s.smc.particles = *o.particles;
  if (o.iterations) s.smc.iterations = *o.iterations;
  if (o.threads) s.smc.threads = *o.threads;
  if (o.backend) s.backend = *o.backend;
  if (o.sequencing) {
    if (*o.sequencing && !sequencing_possible(s.model)) {
      throw std::invalid_argument("--sequencing on: solver profile '" + s.name + "' " + kSequencingNeeds);
    }
    s.sequencing.enabled = *o.sequencing;
  }
}

} // namespace tma::config
