#pragma once
/// @file wind_nominal.hpp
/// @brief The nominal (forecast) wind, "a nominal component representing the wind forecast"
/// (report section "Wind Model"): constant, by altitude layer, or forecasts at given times
/// interpolated in time, as the report did for its real-data days (section "Weather").
#include "aircraft_state.hpp"
#include "hd.hpp"
#include "wind_model.hpp"
#include "wind_table.hpp"

namespace tma {

/// Forecast wind at height z_m and time t_s (seconds since the start of the run).
TMA_HD inline Wind wind_nominal_at(const NominalWind& n, real z_m, real t_s) {
  if (n.kind == NominalKind::Constant) return Wind{n.u_mps, n.v_mps};
  const TableCell c = table_cell(n.at, n.count, n.kind == NominalKind::Layers ? z_m : t_s);
  return Wind{table_value(n.u_table_mps, c), table_value(n.v_table_mps, c)};
}

} // namespace tma
