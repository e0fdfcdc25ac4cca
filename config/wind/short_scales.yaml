# A field that visibly varies over a TMA and a horizon, for looking at the model: the
# report's scales make it almost uniform and frozen (SPEC E9). Neighbouring nodes 10 km
# apart correlate at exp(-1); a = exp(-10/30) = 0.72 per 10 s step.
kind: correlated
correlation:
  beta_per_m: 1.0e-4
  gamma_per_m: 2.0e-4
  time_scale_s: 30
grid: {nx: 3, ny: 3, nz: 2, half_width_m: 10000, z_min_m: 0, z_max_m: 5000}
