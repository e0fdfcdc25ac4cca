# The head-on pair of config/scenarios/head_on.yaml for the live display test (tests/display,
# check_live_advice.mjs): the service's test profile, and the pair set 8 km apart (closing
# at 240 m/s), so close that the first update's plans cannot yet keep 3 NM and the service
# flags the predicted conflict (flags.predicted_conflict); from the next update the plans
# turn them apart (the plant keeps 3.0 NM; at 13 km or more no plan ever conflicts).
name: head-on-close
airport: ../../airports/report_tma.yaml
solver: solver.yaml
max_steps: 40
wind: {kind: iid, iid_sigma_mps: 2.0}
aircraft:
  - id: WEST
    role: departure
    desired_bearing_deg: 90
    target_altitude_m: 3000
    initial: {x_m: -4000, y_m: 0, z_m: 3000, tas_mps: 120, heading_deg: 90}
  - id: EAST
    role: departure
    desired_bearing_deg: 270
    target_altitude_m: 3000
    initial: {x_m: 4000, y_m: 0, z_m: 3000, tas_mps: 120, heading_deg: 270}
