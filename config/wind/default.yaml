# The wind model with every default spelled out (report section "Wind Model", SPEC E9 and
# the defaults table). The same keys form the `wind:` block of a scenario; all optional.
# Read by config::load_wind_settings (tma-wind --config).
kind: correlated            # none | iid | correlated (Lymperopoulos-Lygeros field)
iid_sigma_mps: 2.0          # iid only: sigma of each component, uniform over the TMA
correlation:                # report eq. cov
  sigma_by_altitude:        # sigma(z), linear between entries, held beyond
    - {altitude_m: 0, sigma_mps: 2.0}
    - {altitude_m: 5000, sigma_mps: 3.0}
    - {altitude_m: 10000, sigma_mps: 4.0}
  beta_per_m: 1.6e-6        # horizontal decay
  gamma_per_m: 1.5e-5       # vertical decay
  lambda_per_s: 6.0e-6      # temporal decay (the report's m^-1 is s^-1)
  time_scale_s: 0           # G_t of a = exp(-dt / G_t); 0 means 1 / lambda
grid:
  nx: 2                     # nodes east; nx * ny * nz <= 64
  ny: 2                     # nodes north
  nz: 2                     # nodes up
  half_width_m: 0           # the grid spans [-w, w] east and north; 0 means the TMA radius
  z_min_m: 0
  z_max_m: 10000
nominal:                    # the forecast wind added to the error
  kind: constant            # constant | layers | time_series
  u_mps: 0                  # east
  v_mps: 0                  # north
