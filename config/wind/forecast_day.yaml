# Forecasts updated every 30 minutes (as the report's real-data day was), interpolated
# linearly in time; times are seconds since the start of the run (tma-sim: step * dt).
wind:
  kind: correlated
  nominal:
    kind: time_series
    forecasts:              # [time_s, u_mps, v_mps]
      - [0, 6.0, -2.0]
      - [1800, 7.5, -1.0]
      - [3600, 9.0, 0.5]
      - [5400, 8.0, 2.0]
