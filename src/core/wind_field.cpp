#include "wind_field.hpp"

#include <cmath>
#include <stdexcept>

#include "wind_covariance.hpp"
#include "wind_grid.hpp"

namespace tma {

namespace {

/// Node spacing of an axis from its extent; 0 for a single node.
real spacing(int n, real lo, real hi) { return n > 1 ? (hi - lo) / static_cast<real>(n - 1) : 0.0f; }

}  // namespace

WindGrid make_wind_grid(const WindGridSettings& s, real tma_radius_m) {
  const real w = s.half_width_m > 0.0f ? s.half_width_m : tma_radius_m;
  WindGrid g;
  g.nx = s.nx;
  g.ny = s.ny;
  g.nz = s.nz;
  g.x0_m = -w;
  g.y0_m = -w;
  g.z0_m = s.z_min_m;
  g.dx_m = spacing(s.nx, -w, w);
  g.dy_m = spacing(s.ny, -w, w);
  g.dz_m = spacing(s.nz, s.z_min_m, s.z_max_m);
  return g;
}

WindField::WindField(const WindSettings& settings, const ModelSettings& model) {
  validate_wind_settings(settings);
  if (!(model.dt_s > 0.0f)) throw std::invalid_argument("wind: the model step dt_s must be > 0");
  model_.kind = settings.kind;
  if (settings.kind == WindKind::IidGaussian) {
    model_.iid_sigma_mps = settings.iid_sigma_mps;
    if (settings.iid_sigma_mps == 0.0f) model_.kind = WindKind::None;  // exactly nominal
  } else if (settings.kind == WindKind::Correlated) {
    build_correlated(settings, model);
  }
  build_nominal(settings.nominal);
}

void WindField::build_correlated(const WindSettings& s, const ModelSettings& model) {
  model_.grid = make_wind_grid(s.grid, model.tma_radius_m);
  const WindCorrelationSettings& c = s.correlation;
  bool any_sigma = false;
  for (int iz = 0; iz < model_.grid.nz; ++iz) {
    any_sigma |= wind_sigma_mps(c.sigma_by_altitude, wind_grid_coord(model_.grid.z0_m, model_.grid.dz_m, iz)) > 0.0;
  }
  if (!any_sigma) {  // SPEC E9: R = 0 is singular; the wind is the nominal wind exactly
    model_.kind = WindKind::None;
    return;
  }
  const double a = wind_ar1_coefficient(c, model.dt_s);
  model_.a = static_cast<real>(a);
  // Q Q^T = (1 - a^2) R: the Cholesky factor of a positive multiple of R is the factor of R
  // times the square root of the multiple, so one factorisation gives Q-hat and Q.
  const std::vector<double> q0 = wind_covariance_factor(c, model_.grid);
  const double innovation = std::sqrt(1.0 - a * a);
  std::vector<real> q0f(q0.size()), qf(q0.size());
  for (std::size_t i = 0; i < q0.size(); ++i) {
    q0f[i] = static_cast<real>(q0[i]);
    qf[i] = static_cast<real>(innovation * q0[i]);
  }
  layout_.q0 = append(q0f);
  layout_.q = append(qf);
}

void WindField::build_nominal(const NominalWindSettings& n) {
  NominalWind& nw = model_.nominal;
  nw.kind = n.kind;
  nw.u_mps = n.u_mps;
  nw.v_mps = n.v_mps;
  std::vector<real> at, u, v;
  if (n.kind == NominalKind::Layers) {
    for (const WindLayer& l : n.layers) {
      at.push_back(l.altitude_m);
      u.push_back(l.u_mps);
      v.push_back(l.v_mps);
    }
  } else if (n.kind == NominalKind::TimeSeries) {
    for (const WindForecast& f : n.forecasts) {
      at.push_back(f.time_s);
      u.push_back(f.u_mps);
      v.push_back(f.v_mps);
    }
  }
  if (at.empty()) return;
  nw.count = static_cast<int>(at.size());
  layout_.nominal_at = append(at);
  layout_.nominal_u = append(u);
  layout_.nominal_v = append(v);
}

long WindField::append(const std::vector<real>& values) {
  const long offset = static_cast<long>(storage_.size());
  storage_.insert(storage_.end(), values.begin(), values.end());
  return offset;
}

WindModel WindField::view_on(const real* storage) const {
  auto at = [storage](long offset) { return offset < 0 ? nullptr : storage + offset; };
  WindModel m = model_;
  m.q0 = at(layout_.q0);
  m.q = at(layout_.q);
  m.nominal.at = at(layout_.nominal_at);
  m.nominal.u_table_mps = at(layout_.nominal_u);
  m.nominal.v_table_mps = at(layout_.nominal_v);
  return m;
}

} // namespace tma
