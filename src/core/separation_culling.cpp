#include "separation_culling.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "flight_envelope.hpp"
#include "separation.hpp"
#include "wind_disturbance.hpp"

namespace tma {

namespace {

/// Room for float32 rounding in the rollouts (positions and heights summed in single
/// precision over at most kMaxHorizon steps, fast-math trigonometry): far more than they
/// can differ from the exact sums, far less than changes which pairs are culled.
constexpr double kRelativeSlack = 1e-3;
constexpr double kAbsoluteSlackM = 5.0;

double nominal_speed_bound_mps(const NominalWind& n) {
  if (n.kind == NominalKind::Constant) return std::hypot(static_cast<double>(n.u_mps), static_cast<double>(n.v_mps));
  double largest = 0.0;  // linear interpolation between entries, held beyond: never above the largest entry
  for (int e = 0; e < n.count; ++e) {
    largest = std::max(largest, std::hypot(static_cast<double>(n.u_table_mps[e]), static_cast<double>(n.v_table_mps[e])));
  }
  return largest;
}

/// Largest |W| of one component at any node over `horizon` steps (wind_disturbance.hpp):
/// W(0) = Q-hat v(0), W(k+1) = a W(k) + Q v(k+1), each |v| <= kLargestNormal.
double error_component_bound_mps(const WindModel& m, int horizon) {
  if (m.kind == WindKind::IidGaussian) return std::fabs(static_cast<double>(m.iid_sigma_mps)) * kLargestNormal;
  if (m.kind != WindKind::Correlated) return 0.0;
  const int n = wind_grid_size(m.grid);
  double largest = 0.0;
  for (int node = 0; node < n; ++node) {
    double first = 0.0, next = 0.0;  // L1 norms of the node's rows of Q-hat and Q
    for (int j = 0; j <= node; ++j) {
      first += std::fabs(static_cast<double>(m.q0[node * n + j]));
      next += std::fabs(static_cast<double>(m.q[node * n + j]));
    }
    double w = kLargestNormal * first;
    largest = std::max(largest, w);
    for (int k = 1; k < horizon; ++k) {
      w = std::fabs(static_cast<double>(m.a)) * w + kLargestNormal * next;
      largest = std::max(largest, w);
    }
  }
  return largest;
}

}  // namespace

double wind_speed_bound_mps(const WindModel& m, int horizon) {
  // The error's two components each reach the component bound at most: the vector sqrt(2) times it.
  const double bound = nominal_speed_bound_mps(m.nominal) + std::sqrt(2.0) * error_component_bound_mps(m, horizon);
  return bound * (1.0 + kRelativeSlack) + 0.01;
}

SeparationReach separation_reach_of(const ProblemView& pv, int i, double wind_bound_mps) {
  const AircraftTask& t = pv.tasks[i];
  const EnvelopeLimits state = task_state_envelope(pv.model.envelope, t);
  const EnvelopeLimits control = task_envelope(pv.model.envelope, t);
  const double dt = pv.model.dt_s;
  const int h = pv.model.horizon;
  // Airspeed at a checked step: inside the state envelope (check_state_envelope's tolerance
  // included); the first step flies the initial airspeed, which task_state_envelope admits.
  const double tas_max = static_cast<double>(state.tas_max_mps) + 0.05;
  const double climb = std::max(0.0, std::sin(static_cast<double>(control.climb_max_rad)));
  const double descent = std::max(0.0, std::sin(-static_cast<double>(control.climb_min_rad)));
  const double z0 = t.initial.z_m;
  SeparationReach r;
  r.z_high_m = std::min(z0 + h * dt * tas_max * climb, static_cast<double>(state.z_max_m));
  r.z_low_m = std::max(z0 - h * dt * tas_max * descent, static_cast<double>(state.z_min_m));
  // Below the low-altitude ceiling all the way, the 250 kt limit bounds the airspeed too.
  double tas = tas_max;
  if (state.low_altitude_speed_limit && r.z_high_m < static_cast<double>(state.low_altitude_ceiling_m)) {
    tas = std::min(tas, static_cast<double>(tas_max_at(state, state.low_altitude_ceiling_m - 1.0f)) + 0.05);
  }
  tas = std::max(tas, static_cast<double>(t.initial.tas_mps));  // the first step's
  r.horizontal_m = h * dt * (tas + wind_bound_mps);
  return r;
}

bool may_lose_separation(const ProblemView& pv, int i, int j, const SeparationReach& ri, const SeparationReach& rj) {
  const SeparationMinima planning = planning_minima(pv.model.separation);
  const AircraftState& a = pv.tasks[i].initial;
  const AircraftState& b = pv.tasks[j].initial;
  const double distance = std::hypot(static_cast<double>(a.x_m) - b.x_m, static_cast<double>(a.y_m) - b.y_m);
  const double horizontal_limit = (ri.horizontal_m + rj.horizontal_m + planning.horizontal_m) * (1.0 + kRelativeSlack) +
                                  kAbsoluteSlackM;
  const double gap = std::max(ri.z_low_m - rj.z_high_m, rj.z_low_m - ri.z_high_m);
  const double vertical_limit = planning.vertical_m * (1.0 + kRelativeSlack) + kAbsoluteSlackM;
  // Written so that a NaN (a state no check can trust) keeps the pair.
  const bool far_apart = distance > horizontal_limit;
  const bool layered = gap > vertical_limit;
  return !(far_apart || layered);
}

int cull_separation_pairs(SmcProblem& problem) {
  const int n = problem.n_aircraft();
  for (AircraftTask& t : problem.tasks) t.separation_partners = ~std::uint64_t{0};
  if (!problem.model.separation.cull_distant_pairs || n < 2) return 0;
  const ProblemView pv = problem.view();
  const double wind_bound = wind_speed_bound_mps(pv.wind, pv.model.horizon);
  std::vector<SeparationReach> reach(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) reach[static_cast<std::size_t>(i)] = separation_reach_of(pv, i, wind_bound);
  int culled = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (may_lose_separation(pv, i, j, reach[static_cast<std::size_t>(i)], reach[static_cast<std::size_t>(j)])) continue;
      problem.tasks[static_cast<std::size_t>(i)].separation_partners &= ~(std::uint64_t{1} << j);
      problem.tasks[static_cast<std::size_t>(j)].separation_partners &= ~(std::uint64_t{1} << i);
      ++culled;
    }
  }
  return culled;
}

} // namespace tma
