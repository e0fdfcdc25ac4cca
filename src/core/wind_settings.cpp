#include "wind_settings.hpp"

#include <sstream>
#include <stdexcept>
#include <string>

namespace tma {

namespace {

// Plausible bounds: far beyond any real wind, so they catch unit slips (knots, feet, km).
constexpr double kMaxWindMps = 150.0;
constexpr double kMaxSigmaMps = 50.0;
constexpr double kMinAltitudeM = -1000.0;
constexpr double kMaxAltitudeM = 30000.0;

[[noreturn]] void fail(const std::string& key, double value, const std::string& range) {
  std::ostringstream m;
  m << key << " = " << value << " is out of range " << range;
  throw std::invalid_argument(m.str());
}

/// Rejects NaN too: every comparison with NaN is false.
void check_range(const std::string& key, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream r;
    r << "[" << lo << ", " << hi << "]";
    fail(key, value, r.str());
  }
}

std::string indexed(const std::string& table, std::size_t i, const char* field) {
  return table + "[" + std::to_string(i) + "]." + field;
}

/// Keys of a table must increase strictly, so the piecewise-linear lookup is well defined.
void check_increasing(const std::string& key, double previous, double value) {
  if (!(value > previous)) {
    std::ostringstream r;
    r << "(" << previous << ", inf): the table must be strictly increasing";
    fail(key, value, r.str());
  }
}

void validate_correlation(const WindCorrelationSettings& c) {
  const std::string sigma = "wind.correlation.sigma_by_altitude";
  if (c.sigma_by_altitude.empty()) {
    throw std::invalid_argument(sigma + " is empty: give at least one [altitude_m, sigma_mps]");
  }
  for (std::size_t i = 0; i < c.sigma_by_altitude.size(); ++i) {
    const SigmaPoint& p = c.sigma_by_altitude[i];
    check_range(indexed(sigma, i, "altitude_m"), p.altitude_m, kMinAltitudeM, kMaxAltitudeM);
    if (i > 0) check_increasing(indexed(sigma, i, "altitude_m"), c.sigma_by_altitude[i - 1].altitude_m, p.altitude_m);
    check_range(indexed(sigma, i, "sigma_mps"), p.sigma_mps, 0.0, kMaxSigmaMps);
  }
  check_range("wind.correlation.beta_per_m", c.beta_per_m, 0.0, 1.0);
  check_range("wind.correlation.gamma_per_m", c.gamma_per_m, 0.0, 1.0);
  check_range("wind.correlation.lambda_per_s", c.lambda_per_s, 0.0, 1.0);
  check_range("wind.correlation.time_scale_s", c.time_scale_s, 0.0, 1e9);
  if (c.time_scale_s == 0.0f && !(c.lambda_per_s > 0.0f)) {
    throw std::invalid_argument(
        "wind.correlation.lambda_per_s = 0 is out of range (0, 1] while time_scale_s = 0 "
        "(G_t = 1 / lambda); set lambda_per_s > 0 or time_scale_s > 0");
  }
}

void validate_grid(const WindGridSettings& g) {
  check_range("wind.grid.nx", g.nx, 1, kMaxWindPoints);
  check_range("wind.grid.ny", g.ny, 1, kMaxWindPoints);
  check_range("wind.grid.nz", g.nz, 1, kMaxWindPoints);
  if (g.nx * g.ny * g.nz > kMaxWindPoints) {
    std::ostringstream m;
    m << "wind.grid: nx * ny * nz = " << g.nx * g.ny * g.nz << " nodes is out of range [1, "
      << kMaxWindPoints << "] (the per-rollout state holds at most " << kMaxWindPoints << ")";
    throw std::invalid_argument(m.str());
  }
  check_range("wind.grid.half_width_m", g.half_width_m, 0.0, 1e6);
  check_range("wind.grid.z_min_m", g.z_min_m, kMinAltitudeM, kMaxAltitudeM);
  check_range("wind.grid.z_max_m", g.z_max_m, g.z_min_m, kMaxAltitudeM);
}

void validate_nominal(const NominalWindSettings& n) {
  check_range("wind.nominal.u_mps", n.u_mps, -kMaxWindMps, kMaxWindMps);
  check_range("wind.nominal.v_mps", n.v_mps, -kMaxWindMps, kMaxWindMps);
  const std::string layers = "wind.nominal.layers";
  for (std::size_t i = 0; i < n.layers.size(); ++i) {
    const WindLayer& l = n.layers[i];
    check_range(indexed(layers, i, "altitude_m"), l.altitude_m, kMinAltitudeM, kMaxAltitudeM);
    if (i > 0) check_increasing(indexed(layers, i, "altitude_m"), n.layers[i - 1].altitude_m, l.altitude_m);
    check_range(indexed(layers, i, "u_mps"), l.u_mps, -kMaxWindMps, kMaxWindMps);
    check_range(indexed(layers, i, "v_mps"), l.v_mps, -kMaxWindMps, kMaxWindMps);
  }
  const std::string forecasts = "wind.nominal.forecasts";
  for (std::size_t i = 0; i < n.forecasts.size(); ++i) {
    const WindForecast& f = n.forecasts[i];
    check_range(indexed(forecasts, i, "time_s"), f.time_s, -1e9, 1e9);
    if (i > 0) check_increasing(indexed(forecasts, i, "time_s"), n.forecasts[i - 1].time_s, f.time_s);
    check_range(indexed(forecasts, i, "u_mps"), f.u_mps, -kMaxWindMps, kMaxWindMps);
    check_range(indexed(forecasts, i, "v_mps"), f.v_mps, -kMaxWindMps, kMaxWindMps);
  }
  if (n.kind == NominalKind::Layers && n.layers.empty()) {
    throw std::invalid_argument("wind.nominal.layers is empty but wind.nominal.kind is layers");
  }
  if (n.kind == NominalKind::TimeSeries && n.forecasts.empty()) {
    throw std::invalid_argument("wind.nominal.forecasts is empty but wind.nominal.kind is time_series");
  }
}

}  // namespace

void validate_wind_settings(const WindSettings& s) {
  check_range("wind.iid_sigma_mps", s.iid_sigma_mps, 0.0, kMaxSigmaMps);
  validate_correlation(s.correlation);
  validate_grid(s.grid);
  validate_nominal(s.nominal);
}

} // namespace tma
