#pragma once
/// @file wind_table.hpp
/// @brief Piecewise-linear lookup in a short table with increasing keys, held constant
/// beyond both ends: the nominal wind by altitude or time, and sigma(z) on the host.
#include "constants.hpp"
#include "hd.hpp"

namespace tma {

/// Where a key falls: value = (1 - t) values[i0] + t values[i1].
struct TableCell {
  int i0;
  int i1;
  real t;
};

/// Locates x among `count` (>= 1) strictly increasing keys by bisection; clamps outside.
TMA_HD inline TableCell table_cell(const real* keys, int count, real x) {
  if (count < 2 || x <= keys[0]) return TableCell{0, 0, 0.0f};
  if (x >= keys[count - 1]) return TableCell{count - 1, count - 1, 0.0f};
  int lo = 0, hi = count - 1;  // keys[lo] <= x < keys[hi]
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    if (keys[mid] <= x) lo = mid;
    else hi = mid;
  }
  return TableCell{lo, hi, (x - keys[lo]) / (keys[hi] - keys[lo])};
}

/// The interpolated value; written as (1 - t) a + t b so both ends are reproduced exactly.
TMA_HD inline real table_value(const real* values, TableCell c) {
  return (1.0f - c.t) * values[c.i0] + c.t * values[c.i1];
}

} // namespace tma
