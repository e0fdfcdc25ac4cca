#include "wind_covariance.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "wind_grid.hpp"
#include "wind_table.hpp"

namespace tma {

namespace {

struct Node {
  double x_m, y_m, z_m;
};

std::vector<Node> grid_nodes(const WindGrid& g) {
  std::vector<Node> nodes(static_cast<std::size_t>(wind_grid_size(g)));
  for (int iz = 0; iz < g.nz; ++iz) {
    for (int iy = 0; iy < g.ny; ++iy) {
      for (int ix = 0; ix < g.nx; ++ix) {
        nodes[static_cast<std::size_t>(wind_grid_index(g, ix, iy, iz))] =
            Node{wind_grid_coord(g.x0_m, g.dx_m, ix), wind_grid_coord(g.y0_m, g.dy_m, iy),
                 wind_grid_coord(g.z0_m, g.dz_m, iz)};
      }
    }
  }
  return nodes;
}

/// The sigma-free part of eq. cov: exp(-beta |horizontal distance|) exp(-gamma |dz|).
Eigen::MatrixXd correlation_matrix(const WindCorrelationSettings& c, const std::vector<Node>& nodes) {
  const Eigen::Index n = static_cast<Eigen::Index>(nodes.size());
  Eigen::MatrixXd corr(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      const Node& a = nodes[static_cast<std::size_t>(i)];
      const Node& b = nodes[static_cast<std::size_t>(j)];
      const double horizontal_m = std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
      corr(i, j) = std::exp(-static_cast<double>(c.beta_per_m) * horizontal_m) *
                   std::exp(-static_cast<double>(c.gamma_per_m) * std::fabs(a.z_m - b.z_m));
    }
  }
  return corr;
}

std::vector<double> node_sigmas(const WindCorrelationSettings& c, const std::vector<Node>& nodes) {
  std::vector<double> s;
  for (const Node& p : nodes) s.push_back(wind_sigma_mps(c.sigma_by_altitude, p.z_m));
  return s;
}

}  // namespace

double wind_sigma_mps(const std::vector<SigmaPoint>& table, double z_m) {
  // The same lookup as the device tables (wind_table.hpp), so one rule holds everywhere.
  std::vector<real> at, sigma;
  for (const SigmaPoint& p : table) {
    at.push_back(p.altitude_m);
    sigma.push_back(p.sigma_mps);
  }
  return table_value(sigma.data(), table_cell(at.data(), static_cast<int>(at.size()), static_cast<real>(z_m)));
}

double wind_ar1_coefficient(const WindCorrelationSettings& c, double dt_s) {
  const double g_t_s = c.time_scale_s > 0.0f ? static_cast<double>(c.time_scale_s)
                                             : 1.0 / static_cast<double>(c.lambda_per_s);
  return std::exp(-dt_s / g_t_s);
}

std::vector<double> wind_covariance(const WindCorrelationSettings& c, const WindGrid& g) {
  const std::vector<Node> nodes = grid_nodes(g);
  const std::vector<double> sigma = node_sigmas(c, nodes);
  const Eigen::MatrixXd corr = correlation_matrix(c, nodes);
  const std::size_t n = nodes.size();
  std::vector<double> r(n * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      r[i * n + j] = sigma[i] * sigma[j] * corr(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
    }
  }
  return r;
}

double wind_error_covariance(const WindCorrelationSettings& c, const WindGrid& g, WindPosition p,
                             WindPosition q) {
  const std::vector<double> r = wind_covariance(c, g);
  const std::size_t n = static_cast<std::size_t>(wind_grid_size(g));
  const GridStencil sp = wind_grid_stencil(g, p.x_m, p.y_m, p.z_m);
  const GridStencil sq = wind_grid_stencil(g, q.x_m, q.y_m, q.z_m);
  double sum = 0.0;
  for (int a = 0; a < 8; ++a) {
    for (int b = 0; b < 8; ++b) {
      const std::size_t i = static_cast<std::size_t>(sp.index[a]), j = static_cast<std::size_t>(sq.index[b]);
      sum += static_cast<double>(sp.weight[a]) * r[i * n + j] * static_cast<double>(sq.weight[b]);
    }
  }
  return sum;
}

std::vector<double> wind_covariance_factor(const WindCorrelationSettings& c, const WindGrid& g) {
  // R = S C S with S = diag(sigma(z_i)) and C the correlation matrix. If C = L_C L_C^T then
  // S L_C is lower triangular with a positive diagonal and (S L_C)(S L_C)^T = R: it is the
  // Cholesky factor of R whenever R is positive definite, and it stays valid (zero rows)
  // where sigma(z) = 0, where factoring R itself would fail on a singular matrix.
  const std::vector<Node> nodes = grid_nodes(g);
  const std::vector<double> sigma = node_sigmas(c, nodes);
  const Eigen::LLT<Eigen::MatrixXd> llt(correlation_matrix(c, nodes));
  if (llt.info() != Eigen::Success) {
    std::ostringstream m;
    m << "wind covariance R (report eq. cov) is not positive definite over the " << g.nx << " x "
      << g.ny << " x " << g.nz << " grid with beta_per_m = " << c.beta_per_m
      << ", gamma_per_m = " << c.gamma_per_m
      << ": nodes must be distinct (grid extent > 0 on every axis with more than one node) "
         "and beta_per_m, gamma_per_m > 0 where the grid has several nodes along that direction";
    throw std::runtime_error(m.str());
  }
  const Eigen::MatrixXd l = llt.matrixL();
  const std::size_t n = nodes.size();
  std::vector<double> out(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j <= i; ++j) {
      out[i * n + j] = sigma[i] * l(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
    }
  }
  return out;
}

} // namespace tma
