#include "solver_config.hpp"

#include "core/constants.hpp"

namespace tma::config {

namespace {


real deg(ConfigNode& n, const std::string& key, real fallback_rad, double min_deg, double max_deg) {
  return static_cast<real>(n.number(key, fallback_rad * kRadToDeg, min_deg, max_deg)) * kDegToRad;
}

void read_envelope(ConfigNode n, EnvelopeLimits& e) {
  e.z_min_m = static_cast<real>(n.number("altitude_min_m", e.z_min_m, 0, 5000));
  e.z_max_m = static_cast<real>(n.number("altitude_max_m", e.z_max_m, 1000, 20000));
  e.climb_min_rad = deg(n, "climb_min_deg", e.climb_min_rad, -15, 0);
  e.climb_max_rad = deg(n, "climb_max_deg", e.climb_max_rad, 0, 20);
  e.bank_max_rad = deg(n, "bank_max_deg", e.bank_max_rad, 1, 45);
  e.tas_min_mps = static_cast<real>(n.number("tas_min_mps", e.tas_min_mps, 30, 150));
  e.tas_max_mps = static_cast<real>(n.number("tas_max_mps", e.tas_max_mps, 80, 320));
  e.low_altitude_speed_limit = n.boolean("speed_limit_250kt_below_10000ft", e.low_altitude_speed_limit);
  n.finish();
  if (e.z_min_m >= e.z_max_m) throw ConfigError(n.file(), n.key_path("altitude_min_m"), "must be below altitude_max_m");
  if (e.tas_min_mps >= e.tas_max_mps) throw ConfigError(n.file(), n.key_path("tas_min_mps"), "must be below tas_max_mps");
}

void read_separation(ConfigNode n, SeparationMinima& s) {
  s.horizontal_m = static_cast<real>(n.number("horizontal_nm", s.horizontal_m / kNmToM, 0.5, 20)) * kNmToM;
  s.vertical_m = static_cast<real>(n.number("vertical_ft", s.vertical_m / kFtToM, 100, 5000)) * kFtToM;
  s.planning_buffer_m = static_cast<real>(n.number("planning_buffer_nm", s.planning_buffer_m / kNmToM, 0, 5)) * kNmToM;
  n.finish();
}

void read_landing(ConfigNode n, LandingEnvelope& l) {
  l.radius_m = static_cast<real>(n.number("radius_m", l.radius_m, 1000, 50000));
  l.cone_rad = deg(n, "cone_deg", l.cone_rad, 1, 45);
  l.glide_rad = deg(n, "glide_deg", l.glide_rad, 1, 6);
  l.glide_tol_rad = deg(n, "glide_tolerance_deg", l.glide_tol_rad, 0.1, 3);
  l.tas_max_mps = static_cast<real>(n.number("tas_max_mps", l.tas_max_mps, 50, 150));
  n.finish();
}

void read_approach(ConfigNode n, ApproachConfigSettings& a) {
  a.distance_m = static_cast<real>(n.number("within_m", a.distance_m, 0, 60000));
  a.tas_below_mps = static_cast<real>(n.number("tas_below_mps", a.tas_below_mps, 0, 200));
  a.gear_below_m = static_cast<real>(n.number("gear_below_m", a.gear_below_m, 0, 3000));
  n.finish();
}

void check_sum_one(const ConfigNode& n, const std::string& key, double sum) {
  if (sum < 0.999 || sum > 1.001) {
    throw ConfigError(n.file(), n.key_path(key), "weights must sum to 1 (they sum to " + std::to_string(sum) + ")");
  }
}

void read_weights(ConfigNode n, DepartureWeights& d, ArrivalWeights& a) {
  ConfigNode dn = n.child("departure");
  d.bearing = static_cast<real>(dn.number("bearing", d.bearing, 0, 1));
  d.fuel = static_cast<real>(dn.number("fuel", d.fuel, 0, 1));
  d.altitude = static_cast<real>(dn.number("altitude", d.altitude, 0, 1));
  d.speed = static_cast<real>(dn.number("speed", d.speed, 0, 1));
  dn.finish();
  check_sum_one(n, "departure", d.bearing + d.fuel + d.altitude + d.speed);
  ConfigNode an = n.child("arrival");
  a.heading = static_cast<real>(an.number("heading", a.heading, 0, 1));
  a.descent = static_cast<real>(an.number("descent", a.descent, 0, 1));
  a.fuel = static_cast<real>(an.number("fuel", a.fuel, 0, 1));
  a.speed = static_cast<real>(an.number("approach_speed", a.speed, 0, 1));
  an.finish();
  check_sum_one(n, "arrival", a.heading + a.descent + a.fuel + a.speed);
  n.finish();
}

void read_approach_speed(ConfigNode n, ApproachSpeedProfile& p) {
  p.entry_tas_mps = static_cast<real>(n.number("entry_tas_mps", p.entry_tas_mps, 60, 200));
  p.gate_tas_mps = static_cast<real>(n.number("gate_tas_mps", p.gate_tas_mps, 50, 150));
  p.ramp_m = static_cast<real>(n.number("ramp_m", p.ramp_m, 1000, 100000));
  n.finish();
}

void read_scales(ConfigNode n, CostScales& s) {
  s.speed_mps = static_cast<real>(n.number("speed_mps", s.speed_mps, 1, 200));
  s.descent_rad = deg(n, "descent_deg", s.descent_rad, 0.5, 45);
  n.finish();
}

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
  c.cuda_warps_per_sm = static_cast<int>(node.integer("cuda_warps_per_sm", c.cuda_warps_per_sm, 0, 64));

  ConfigNode smc = node.child("smc");
  c.smc.particles = static_cast<int>(smc.integer("particles", c.smc.particles, 2, 1 << 22));
  c.smc.iterations = static_cast<int>(smc.integer("iterations", c.smc.iterations, 1, 10000));
  c.smc.seed = static_cast<std::uint64_t>(smc.integer("seed", static_cast<long long>(c.smc.seed), 0, 1LL << 62));
  c.smc.threads = static_cast<int>(smc.integer("threads", c.smc.threads, 0, 1024));
  c.smc.warm_start = smc.boolean("warm_start", c.smc.warm_start);
  c.smc.warm_start_fraction = smc.number("warm_start_fraction", c.smc.warm_start_fraction, 0, 1);
  ConfigNode sch = smc.child("schedule");
  c.smc.schedule.base = sch.number("base", c.smc.schedule.base, 1, 1000);
  c.smc.schedule.scale = sch.number("scale", c.smc.schedule.scale, 0, 1000);
  c.smc.schedule.rate = sch.number("rate", c.smc.schedule.rate, 0, 1);
  sch.finish();
  ConfigNode per = smc.child("perturbation");
  c.smc.perturbation.throttle = static_cast<real>(per.number("throttle", c.smc.perturbation.throttle, 0, 1));
  c.smc.perturbation.bank_rad = deg(per, "bank_deg", c.smc.perturbation.bank_rad, 0, 20);
  c.smc.perturbation.climb_rad = deg(per, "climb_deg", c.smc.perturbation.climb_rad, 0, 10);
  per.finish();
  smc.finish();
  if (c.smc.schedule.samples(c.smc.iterations) > 65535) {
    throw ConfigError(node.file(), node.key_path("smc.schedule"), "SampleSchedule(J_max) exceeds 65,535 samples");
  }

  ConfigNode mpc = node.child("mpc");
  c.model.horizon = static_cast<int>(mpc.integer("horizon", c.model.horizon, 1, kMaxHorizon));
  c.model.dt_s = static_cast<real>(mpc.number("dt_s", c.model.dt_s, 1, 120));
  mpc.finish();

  ConfigNode model = node.child("model");
  read_envelope(model.child("envelope"), c.model.envelope);
  read_separation(model.child("separation"), c.model.separation);
  read_landing(model.child("landing"), c.model.landing);
  {
    ConfigNode flow = model.child("flow_field");
    c.model.flow.max_radius_m = static_cast<real>(flow.number("max_radius_m", c.model.flow.max_radius_m, 0, 200000));
    flow.finish();
  }
  read_approach(model.child("approach_configuration"), c.model.approach);
  read_weights(model.child("weights"), c.model.departure_weights, c.model.arrival_weights);
  read_approach_speed(model.child("approach_speed"), c.model.approach_speed);
  read_scales(model.child("scales"), c.model.scales);
  model.finish();
  node.finish();
  return c;
}

SolverConfig load_solver_config(const std::string& path) {
  ConfigNode root = ConfigNode::load_file(path);
  return read_solver_config(root);
}

} // namespace tma::config
