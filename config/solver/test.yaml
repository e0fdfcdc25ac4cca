# Small profile for the test suite: enough to land and separate, fast on 2 cores.
name: test
backend: cpu
smc:
  particles: 256
  iterations: 16
  seed: 1
  warm_start: true
  warm_start_fraction: 0.1
mpc:
  horizon: 6
  dt_s: 10
model:
  # The report's arrival cost (heading 0.25, descent 0.65, fuel 0.10) rewards the 3-degree
  # path but never slowing down, so with a 60 s horizon arrivals meet the landing envelope
  # too fast and circle (measured on the mixed scenario: 5 of 10 arrivals still airborne
  # after 300 steps). 0.20 of the descent weight moves to the approach-speed term
  # (src/core/costs/approach_speed.hpp); solver/report.yaml keeps the report's table.
  weights:
    arrival: {heading: 0.25, descent: 0.45, fuel: 0.10, approach_speed: 0.20}
  # Plans sat at exactly 3 NM and the plant's own wind closed the gap now and then (one
  # loss in 10 seeds of the mixed scenario); a 0.25 NM planning buffer removed it and saved
  # fuel. The plant and every report measure the 3 NM minimum itself.
  separation: {planning_buffer_nm: 0.25}
