#include "wind_config.hpp"

#include <stdexcept>

namespace tma::config {

namespace {

constexpr double kMaxWindMps = 100.0;

void read_correlation(ConfigNode n, WindCorrelationSettings& c) {
  if (n.has("sigma_by_altitude")) {
    c.sigma_by_altitude.clear();
    for (ConfigNode& p : n.sequence("sigma_by_altitude")) {
      c.sigma_by_altitude.push_back({static_cast<real>(p.required_number("altitude_m", -500, 20000)),
                                     static_cast<real>(p.required_number("sigma_mps", 0, 30))});
      p.finish();
    }
  } else {
    n.sequence("sigma_by_altitude");
  }
  c.beta_per_m = static_cast<real>(n.number("beta_per_m", c.beta_per_m, 0, 1));
  c.gamma_per_m = static_cast<real>(n.number("gamma_per_m", c.gamma_per_m, 0, 1));
  c.lambda_per_s = static_cast<real>(n.number("lambda_per_s", c.lambda_per_s, 1e-9, 1));
  c.time_scale_s = static_cast<real>(n.number("time_scale_s", c.time_scale_s, 0, 1e9));
  n.finish();
}

void read_grid(ConfigNode n, WindGridSettings& g) {
  g.nx = static_cast<int>(n.integer("nx", g.nx, 1, kMaxWindPoints));
  g.ny = static_cast<int>(n.integer("ny", g.ny, 1, kMaxWindPoints));
  g.nz = static_cast<int>(n.integer("nz", g.nz, 1, kMaxWindPoints));
  g.half_width_m = static_cast<real>(n.number("half_width_m", g.half_width_m, 0, 500000));
  g.z_min_m = static_cast<real>(n.number("z_min_m", g.z_min_m, -500, 20000));
  g.z_max_m = static_cast<real>(n.number("z_max_m", g.z_max_m, -500, 20000));
  n.finish();
  if (g.nx * g.ny * g.nz > kMaxWindPoints) {
    throw ConfigError(n.file(), n.path(), "nx * ny * nz = " + std::to_string(g.nx * g.ny * g.nz) +
                                              " exceeds the largest grid, " + std::to_string(kMaxWindPoints) + " nodes");
  }
}

void read_nominal(ConfigNode n, NominalWindSettings& w) {
  const std::string kind = n.text("kind", "constant", {"constant", "layers", "time_series"});
  w.kind = kind == "constant" ? NominalKind::Constant : (kind == "layers" ? NominalKind::Layers : NominalKind::TimeSeries);
  w.u_mps = static_cast<real>(n.number("u_mps", w.u_mps, -kMaxWindMps, kMaxWindMps));
  w.v_mps = static_cast<real>(n.number("v_mps", w.v_mps, -kMaxWindMps, kMaxWindMps));
  for (ConfigNode& l : n.sequence("layers")) {
    w.layers.push_back({static_cast<real>(l.required_number("altitude_m", -500, 20000)),
                        static_cast<real>(l.required_number("u_mps", -kMaxWindMps, kMaxWindMps)),
                        static_cast<real>(l.required_number("v_mps", -kMaxWindMps, kMaxWindMps))});
    l.finish();
  }
  for (ConfigNode& f : n.sequence("forecasts")) {
    w.forecasts.push_back({static_cast<real>(f.required_number("time_s", 0, 1e8)),
                           static_cast<real>(f.required_number("u_mps", -kMaxWindMps, kMaxWindMps)),
                           static_cast<real>(f.required_number("v_mps", -kMaxWindMps, kMaxWindMps))});
    f.finish();
  }
  n.finish();
  if (w.kind == NominalKind::Layers && w.layers.empty()) throw ConfigError(n.file(), n.key_path("layers"), "required for kind layers");
  if (w.kind == NominalKind::TimeSeries && w.forecasts.empty()) {
    throw ConfigError(n.file(), n.key_path("forecasts"), "required for kind time_series");
  }
}

}  // namespace

WindSettings read_wind_settings(ConfigNode n) {
  WindSettings w;
  const std::string kind = n.text("kind", "correlated", {"none", "iid", "correlated"});
  w.kind = kind == "none" ? WindKind::None : (kind == "iid" ? WindKind::IidGaussian : WindKind::Correlated);
  w.iid_sigma_mps = static_cast<real>(n.number("iid_sigma_mps", w.iid_sigma_mps, 0, 30));
  read_correlation(n.child("correlation"), w.correlation);
  read_grid(n.child("grid"), w.grid);
  read_nominal(n.child("nominal"), w.nominal);
  n.finish();
  try {
    validate_wind_settings(w);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(n.file(), "", e.what());
  }
  return w;
}

WindSettings load_wind_settings(const std::string& path) { return read_wind_settings(ConfigNode::load_file(path)); }

} // namespace tma::config
