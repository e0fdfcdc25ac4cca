# Two aircraft set on a head-on course at the same height: the optimiser must keep them
# 3 NM or 1,000 ft apart in the plant. Both are departures flying across the TMA, aimed
# at each other's position.
name: head-on
airport: ../airports/report_tma.yaml
solver: ../solver/cpu.yaml
max_steps: 80
wind: {kind: correlated}  # Lymperopoulos-Lygeros field, report defaults (SPEC E9)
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
