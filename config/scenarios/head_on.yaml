# Two aircraft set on a head-on course at the same height: the optimiser must keep them
# 3 NM or 1,000 ft apart in the plant. Both are departures flying across the TMA, aimed
# at each other's position.
name: head-on
airport: ../airports/report_tma.yaml
solver: ../solver/cpu.yaml
max_steps: 80
# The i.i.d. wind: with the correlated field (test profile, seed 1) the pair turned apart at
# 14 NM, so the test's check that avoidance was exercised (they came within 20 km) failed.
wind: {kind: iid, iid_sigma_mps: 2.0}
aircraft:
  - id: WEST
    role: departure
    desired_bearing_deg: 90
    target_altitude_m: 3000
    initial: {x_m: -20000, y_m: 0, z_m: 3000, tas_mps: 120, heading_deg: 90}
  - id: EAST
    role: departure
    desired_bearing_deg: 270
    target_altitude_m: 3000
    initial: {x_m: 20000, y_m: 0, z_m: 3000, tas_mps: 120, heading_deg: 270}
