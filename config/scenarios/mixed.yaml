# The report's standard scenario (section "Standard Arrivals and Departures"): 10 arrivals
# and 10 departures joining at fixed times spread over 100 MPC steps, on the report's TMA.
# Arrivals enter every 10 steps from the eastern half of the boundary (the flow field sends
# western entries on long loops through the departure stream); departures leave every 10
# steps, offset by 5, towards bearings spread over the western half.
name: mixed
airport: ../airports/report_tma.yaml
solver: ../solver/cpu.yaml
max_steps: 300
wind: {kind: correlated}  # Lymperopoulos-Lygeros field, report defaults (SPEC E9)
aircraft:
  - {id: ARR01, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 90}
  - {id: DEP01, role: departure, type: A320, entry_step: 5, desired_bearing_deg: 270}
  - {id: ARR02, role: arrival, type: A320, entry_step: 10, entry_bearing_deg: 60}
  - {id: DEP02, role: departure, type: A320, entry_step: 15, desired_bearing_deg: 300}
  - {id: ARR03, role: arrival, type: A320, entry_step: 20, entry_bearing_deg: 120}
  - {id: DEP03, role: departure, type: A320, entry_step: 25, desired_bearing_deg: 240}
  - {id: ARR04, role: arrival, type: A320, entry_step: 30, entry_bearing_deg: 30}
  - {id: DEP04, role: departure, type: A320, entry_step: 35, desired_bearing_deg: 330}
  - {id: ARR05, role: arrival, type: A320, entry_step: 40, entry_bearing_deg: 150}
  - {id: DEP05, role: departure, type: A320, entry_step: 45, desired_bearing_deg: 210}
  - {id: ARR06, role: arrival, type: A320, entry_step: 50, entry_bearing_deg: 75}
  - {id: DEP06, role: departure, type: A320, entry_step: 55, desired_bearing_deg: 0}
  - {id: ARR07, role: arrival, type: A320, entry_step: 60, entry_bearing_deg: 105}
  - {id: DEP07, role: departure, type: A320, entry_step: 65, desired_bearing_deg: 180}
  - {id: ARR08, role: arrival, type: A320, entry_step: 70, entry_bearing_deg: 45}
  - {id: DEP08, role: departure, type: A320, entry_step: 75, desired_bearing_deg: 285}
  - {id: ARR09, role: arrival, type: A320, entry_step: 80, entry_bearing_deg: 135}
  - {id: DEP09, role: departure, type: A320, entry_step: 85, desired_bearing_deg: 255}
  - {id: ARR10, role: arrival, type: A320, entry_step: 90, entry_bearing_deg: 90}
  - {id: DEP10, role: departure, type: A320, entry_step: 95, desired_bearing_deg: 315}
