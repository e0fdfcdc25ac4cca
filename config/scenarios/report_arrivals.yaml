# The report's single-arrival set: 12 arrivals entering the TMA boundary at 30 degree intervals.
name: report-arrivals
airport: ../airports/report_tma.yaml
solver: ../solver/cpu.yaml
independent: true   # each aircraft is simulated alone, as in the report
max_steps: 200
wind: {kind: correlated}  # Lymperopoulos-Lygeros field, report defaults (SPEC E9)
aircraft:
  - {id: ARR000, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 0}
  - {id: ARR030, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 30}
  - {id: ARR060, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 60}
  - {id: ARR090, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 90}
  - {id: ARR120, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 120}
  - {id: ARR150, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 150}
  - {id: ARR180, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 180}
  - {id: ARR210, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 210}
  - {id: ARR240, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 240}
  - {id: ARR270, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 270}
  - {id: ARR300, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 300}
  - {id: ARR330, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 330}
