#include "service_config.hpp"

#include <algorithm>
#include <filesystem>

#include "adapters/config/airport_config.hpp"
#include "adapters/config/config_error.hpp"
#include "adapters/config/config_node.hpp"
#include "adapters/config/wind_config.hpp"

namespace tma::service {

namespace {

std::string relative_to(const std::string& file, const std::string& target) {
  if (target.empty() || std::filesystem::path(target).is_absolute()) return target;
  return (std::filesystem::path(file).parent_path() / target).lexically_normal().string();
}

ClockSettings read_clock(config::ConfigNode n) {
  ClockSettings c;
  c.mode = n.text("mode", "realtime", {"realtime", "lockstep"}) == "lockstep" ? ClockMode::Lockstep : ClockMode::Realtime;
  c.rate = n.number("rate", c.rate, 0.01, 1000.0);
  c.budget_fraction = n.number("budget_fraction", c.budget_fraction, 0.001, 0.95);
  c.publish_fraction = n.number("publish_fraction", c.publish_fraction, 0.002, 0.99);
  c.phase_fraction = n.number("phase_fraction", c.phase_fraction, 0.0, 0.5);
  c.frame_wait_s = n.number("frame_wait_s", c.frame_wait_s, 0.1, 3600.0);
  if (c.publish_fraction <= c.budget_fraction) {
    throw config::ConfigError(n.file(), n.key_path("publish_fraction"),
                              "must be above budget_fraction (" + std::to_string(c.budget_fraction) + ")");
  }
  n.finish();
  return c;
}

SourceLimits read_source_limits(config::ConfigNode n, double interval_s) {
  SourceLimits l;
  l.probation_s = n.number("probation_s", std::min(3.0 * interval_s, 3600.0), 0.0, 3600.0);
  l.max_aircraft = static_cast<std::uint32_t>(n.integer("max_aircraft", l.max_aircraft, 1, 5000));
  l.new_ids_per_s = n.number("new_ids_per_s", l.new_ids_per_s, 0.001, 1000.0);
  l.burst_ids = static_cast<std::uint32_t>(n.integer("burst_ids", l.burst_ids, 1, 5000));
  l.max_sources = static_cast<std::uint32_t>(n.integer("max_sources", l.max_sources, 1, 4096));
  n.finish();
  return l;
}

PictureSettings read_picture(config::ConfigNode n, double interval_s, double rate) {
  PictureSettings p;
  // Defaults in intervals, held inside the ranges a file may set (a long interval must not
  // make a default that the same key would refuse).
  constexpr double kMaxAgeS = 3600.0;
  p.stale_after_s = n.number("stale_after_s", std::min(2.0 * interval_s, kMaxAgeS), 0.1, kMaxAgeS);
  p.future_after_s = n.number("future_after_s", std::min(2.0 * interval_s, kMaxAgeS), 0.1, kMaxAgeS);
  // Two more intervals: the longest stall of the states reader seen under a flood on two
  // cores was about three intervals at K = 20.
  p.coast_s = n.number("coast_s", std::min(p.stale_after_s + 2.0 * interval_s, kMaxAgeS), p.stale_after_s, kMaxAgeS);
  p.rate = rate;
  p.sources = read_source_limits(n.child("sources"), interval_s);
  n.finish();
  return p;
}

DdsSettings read_dds(config::ConfigNode n, const std::string& file) {
  DdsSettings d;
  d.domain = static_cast<int>(n.integer("domain", 0, 0, 232));
  d.qos_file = relative_to(file, n.required_text("qos_file"));
  d.network = n.text("network", d.network, {"loopback", "host"});
  config::ConfigNode t = n.child("topics");
  d.topics.states = t.text("states", d.topics.states);
  d.topics.frames = t.text("frames", d.topics.frames);
  d.topics.advisories = t.text("advisories", d.topics.advisories);
  d.topics.status = t.text("status", d.topics.status);
  t.finish();
  config::ConfigNode sec = n.child("security");
  d.security.enabled = sec.boolean("enabled", false);
  d.security.dir = relative_to(file, sec.text("dir", ""));
  if (d.security.enabled) {
    std::error_code ec;
    if (d.security.dir.empty()) {
      throw config::ConfigError(file, sec.key_path("dir"),
                                "required when enabled is true: the folder made by scripts/dds-security.sh");
    }
    if (!std::filesystem::is_directory(d.security.dir, ec)) {
      throw config::ConfigError(file, sec.key_path("dir"),
                                "'" + d.security.dir + "' is not a folder (make it with scripts/dds-security.sh " +
                                    d.security.dir + ")");
    }
  }
  sec.finish();
  n.finish();
  return d;
}

}  // namespace

void use_solver_profile(ServiceConfig& c, const std::string& solver_path) {
  c.solver_path = solver_path;
  c.solver = config::load_solver_config(solver_path);
  // The prediction model's TMA is the airport's, as in tma-sim.
  c.solver.model.tma_radius_m = c.airport.tma_radius_m;
}

ServiceConfig load_service_config(const std::string& path) {
  config::ConfigNode root = config::ConfigNode::load_file(path);
  ServiceConfig c;
  c.file = path;
  c.name = root.text("name", c.name);
  c.airport = config::load_airport_config(relative_to(path, root.required_text("airport")));
  use_solver_profile(c, relative_to(path, root.required_text("solver")));
  c.wind = config::read_wind_settings(root.child("wind"));
  c.openap_dir = relative_to(path, root.text("openap_dir", ""));
  c.clock = read_clock(root.child("clock"));
  c.picture = read_picture(root.child("picture"), c.interval_s(), c.clock.rate);
  c.dds = read_dds(root.child("dds"), path);
  root.finish();
  return c;
}

} // namespace tma::service
