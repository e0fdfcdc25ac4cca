# Two aircraft set on a head-on course at the same height: the optimiser must keep them
# 3 NM or 1,000 ft apart in the plant. Both are departures flying across the TMA, aimed
# at each other's position, 24 km apart: closing at 240 m/s, the conflict is inside the
# test profile's 60 s horizon from the first update or two. From 40 km apart whether they
# met at all was up to where the first updates' draws sent them (6 seeds, SPEC's 2 deg bank
# perturbation: 4 turned apart at 12-16 NM).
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
    initial: {x_m: -12000, y_m: 0, z_m: 3000, tas_mps: 120, heading_deg: 90}
  - id: EAST
    role: departure
    desired_bearing_deg: 270
    target_altitude_m: 3000
    initial: {x_m: 12000, y_m: 0, z_m: 3000, tas_mps: 120, heading_deg: 270}
