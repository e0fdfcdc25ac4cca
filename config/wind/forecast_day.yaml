# Forecasts updated every 30 minutes (as for the report's real-data day), interpolated
# linearly in time; times are seconds since the start of the run (tma-sim: step * dt).
kind: correlated
nominal:
  kind: time_series
  forecasts:
    - {time_s: 0, u_mps: 6.0, v_mps: -2.0}
    - {time_s: 1800, u_mps: 7.5, v_mps: -1.0}
    - {time_s: 3600, u_mps: 9.0, v_mps: 0.5}
    - {time_s: 5400, u_mps: 8.0, v_mps: 2.0}
