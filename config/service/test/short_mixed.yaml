# A short mixed scenario for the DDS integration tests (tests/service): two arrivals that
# start on the approach and two departures, all done in about 40 steps, on the report's TMA.
name: short-mixed
airport: ../../airports/report_tma.yaml
solver: solver.yaml
max_steps: 80
wind: {kind: iid, iid_sigma_mps: 2.0}
aircraft:
  - id: ARR1
    role: arrival
    initial: {x_m: 14000, y_m: 0, z_m: 650, tas_mps: 95, heading_deg: 270}
  - id: DEP1
    role: departure
    entry_step: 0
    desired_bearing_deg: 300
  - id: ARR2
    role: arrival
    entry_step: 3
    initial: {x_m: 16000, y_m: 3000, z_m: 800, tas_mps: 100, heading_deg: 260}
  - id: DEP2
    role: departure
    entry_step: 10
    desired_bearing_deg: 240
