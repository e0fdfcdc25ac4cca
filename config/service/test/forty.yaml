# 40 aircraft for tma-display's load check (tests/display/browser/load_check.mjs, issue 19:
# "40 aircraft at a 20x clock"): the bench scenario's 40 (config/scenarios/bench.yaml, all
# active from update 0; arrivals on a 30 km ring, departures on an inner ring at different
# heights) flown for 60 updates with the service's test profile, 30 s of wall time at 20x.
name: forty
airport: ../../airports/report_tma.yaml
solver: solver.yaml
max_steps: 60
wind: {kind: iid, iid_sigma_mps: 2.0}
aircraft:
  - {id: B00, role: arrival, entry_bearing_deg: 0}
  - {id: B01, role: departure, desired_bearing_deg: 9, initial: {x_m: 2503, y_m: 15803, z_m: 1500, tas_mps: 120, heading_deg: 9}}
  - {id: B02, role: arrival, entry_bearing_deg: 18}
  - {id: B03, role: departure, desired_bearing_deg: 27, initial: {x_m: 7264, y_m: 14256, z_m: 1850, tas_mps: 120, heading_deg: 27}}
  - {id: B04, role: arrival, entry_bearing_deg: 36}
  - {id: B05, role: departure, desired_bearing_deg: 45, initial: {x_m: 11314, y_m: 11314, z_m: 2200, tas_mps: 120, heading_deg: 45}}
  - {id: B06, role: arrival, entry_bearing_deg: 54}
  - {id: B07, role: departure, desired_bearing_deg: 63, initial: {x_m: 14256, y_m: 7264, z_m: 2550, tas_mps: 120, heading_deg: 63}}
  - {id: B08, role: arrival, entry_bearing_deg: 72}
  - {id: B09, role: departure, desired_bearing_deg: 81, initial: {x_m: 15803, y_m: 2503, z_m: 2900, tas_mps: 120, heading_deg: 81}}
  - {id: B10, role: arrival, entry_bearing_deg: 90}
  - {id: B11, role: departure, desired_bearing_deg: 99, initial: {x_m: 15803, y_m: -2503, z_m: 3250, tas_mps: 120, heading_deg: 99}}
  - {id: B12, role: arrival, entry_bearing_deg: 108}
  - {id: B13, role: departure, desired_bearing_deg: 117, initial: {x_m: 14256, y_m: -7264, z_m: 1500, tas_mps: 120, heading_deg: 117}}
  - {id: B14, role: arrival, entry_bearing_deg: 126}
  - {id: B15, role: departure, desired_bearing_deg: 135, initial: {x_m: 11314, y_m: -11314, z_m: 1850, tas_mps: 120, heading_deg: 135}}
  - {id: B16, role: arrival, entry_bearing_deg: 144}
  - {id: B17, role: departure, desired_bearing_deg: 153, initial: {x_m: 7264, y_m: -14256, z_m: 2200, tas_mps: 120, heading_deg: 153}}
  - {id: B18, role: arrival, entry_bearing_deg: 162}
  - {id: B19, role: departure, desired_bearing_deg: 171, initial: {x_m: 2503, y_m: -15803, z_m: 2550, tas_mps: 120, heading_deg: 171}}
  - {id: B20, role: arrival, entry_bearing_deg: 180}
  - {id: B21, role: departure, desired_bearing_deg: 189, initial: {x_m: -2503, y_m: -15803, z_m: 2900, tas_mps: 120, heading_deg: 189}}
  - {id: B22, role: arrival, entry_bearing_deg: 198}
  - {id: B23, role: departure, desired_bearing_deg: 207, initial: {x_m: -7264, y_m: -14256, z_m: 3250, tas_mps: 120, heading_deg: 207}}
  - {id: B24, role: arrival, entry_bearing_deg: 216}
  - {id: B25, role: departure, desired_bearing_deg: 225, initial: {x_m: -11314, y_m: -11314, z_m: 1500, tas_mps: 120, heading_deg: 225}}
  - {id: B26, role: arrival, entry_bearing_deg: 234}
  - {id: B27, role: departure, desired_bearing_deg: 243, initial: {x_m: -14256, y_m: -7264, z_m: 1850, tas_mps: 120, heading_deg: 243}}
  - {id: B28, role: arrival, entry_bearing_deg: 252}
  - {id: B29, role: departure, desired_bearing_deg: 261, initial: {x_m: -15803, y_m: -2503, z_m: 2200, tas_mps: 120, heading_deg: 261}}
  - {id: B30, role: arrival, entry_bearing_deg: 270}
  - {id: B31, role: departure, desired_bearing_deg: 279, initial: {x_m: -15803, y_m: 2503, z_m: 2550, tas_mps: 120, heading_deg: 279}}
  - {id: B32, role: arrival, entry_bearing_deg: 288}
  - {id: B33, role: departure, desired_bearing_deg: 297, initial: {x_m: -14256, y_m: 7264, z_m: 2900, tas_mps: 120, heading_deg: 297}}
  - {id: B34, role: arrival, entry_bearing_deg: 306}
  - {id: B35, role: departure, desired_bearing_deg: 315, initial: {x_m: -11314, y_m: 11314, z_m: 3250, tas_mps: 120, heading_deg: 315}}
  - {id: B36, role: arrival, entry_bearing_deg: 324}
  - {id: B37, role: departure, desired_bearing_deg: 333, initial: {x_m: -7264, y_m: 14256, z_m: 1500, tas_mps: 120, heading_deg: 333}}
  - {id: B38, role: arrival, entry_bearing_deg: 342}
  - {id: B39, role: departure, desired_bearing_deg: 351, initial: {x_m: -2503, y_m: 15803, z_m: 1850, tas_mps: 120, heading_deg: 351}}
