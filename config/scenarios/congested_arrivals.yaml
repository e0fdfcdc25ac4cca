# The report's congested arrival schedule (section "Congested Arrival Schedule"): 24
# arrivals from random places on the TMA boundary, introduced gradually over about 100 MPC
# steps and removed as they land; no departures. The report saw at most 8 at once. Entry
# every 4 steps with a jitter of one step either way; bearings drawn every 5 deg round the
# boundary, each at least 20 deg from any arrival that entered in the 12 steps before (two
# entries closer than that would start inside the separation minima). Drawn once with
# Python's random.Random(18) and kept here. No runway management: the arrivals sequence
# themselves through the separation constraint alone, as in the report.
name: congested-arrivals
airport: ../airports/report_tma.yaml
solver: ../solver/test.yaml
max_steps: 400
wind: {kind: correlated}  # Lymperopoulos-Lygeros field, report defaults (SPEC E9)
aircraft:
  - {id: ARR01, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 75}
  - {id: ARR02, role: arrival, type: A320, entry_step: 5, entry_bearing_deg: 285}
  - {id: ARR03, role: arrival, type: A320, entry_step: 8, entry_bearing_deg: 150}
  - {id: ARR04, role: arrival, type: A320, entry_step: 11, entry_bearing_deg: 310}
  - {id: ARR05, role: arrival, type: A320, entry_step: 17, entry_bearing_deg: 115}
  - {id: ARR06, role: arrival, type: A320, entry_step: 20, entry_bearing_deg: 185}
  - {id: ARR07, role: arrival, type: A320, entry_step: 24, entry_bearing_deg: 165}
  - {id: ARR08, role: arrival, type: A320, entry_step: 27, entry_bearing_deg: 75}
  - {id: ARR09, role: arrival, type: A320, entry_step: 32, entry_bearing_deg: 330}
  - {id: ARR10, role: arrival, type: A320, entry_step: 37, entry_bearing_deg: 110}
  - {id: ARR11, role: arrival, type: A320, entry_step: 39, entry_bearing_deg: 150}
  - {id: ARR12, role: arrival, type: A320, entry_step: 43, entry_bearing_deg: 230}
  - {id: ARR13, role: arrival, type: A320, entry_step: 49, entry_bearing_deg: 320}
  - {id: ARR14, role: arrival, type: A320, entry_step: 51, entry_bearing_deg: 190}
  - {id: ARR15, role: arrival, type: A320, entry_step: 56, entry_bearing_deg: 0}
  - {id: ARR16, role: arrival, type: A320, entry_step: 60, entry_bearing_deg: 255}
  - {id: ARR17, role: arrival, type: A320, entry_step: 63, entry_bearing_deg: 340}
  - {id: ARR18, role: arrival, type: A320, entry_step: 68, entry_bearing_deg: 170}
  - {id: ARR19, role: arrival, type: A320, entry_step: 72, entry_bearing_deg: 190}
  - {id: ARR20, role: arrival, type: A320, entry_step: 77, entry_bearing_deg: 70}
  - {id: ARR21, role: arrival, type: A320, entry_step: 80, entry_bearing_deg: 305}
  - {id: ARR22, role: arrival, type: A320, entry_step: 85, entry_bearing_deg: 90}
  - {id: ARR23, role: arrival, type: A320, entry_step: 88, entry_bearing_deg: 120}
  - {id: ARR24, role: arrival, type: A320, entry_step: 91, entry_bearing_deg: 275}
