# The report's single-departure set: 12 departures with desired bearings at 30 degree intervals.
name: report-departures
airport: ../airports/report_tma.yaml
solver: ../solver/cpu.yaml
independent: true   # each aircraft is simulated alone, as in the report
max_steps: 200
wind: {kind: correlated}  # Lymperopoulos-Lygeros field, report defaults (SPEC E9)
aircraft:
  - {id: DEP000, role: departure, type: A320, entry_step: 0, desired_bearing_deg: 0}
  - {id: DEP030, role: departure, type: A320, entry_step: 0, desired_bearing_deg: 30}
  - {id: DEP060, role: departure, type: A320, entry_step: 0, desired_bearing_deg: 60}
  - {id: DEP090, role: departure, type: A320, entry_step: 0, desired_bearing_deg: 90}
  - {id: DEP120, role: departure, type: A320, entry_step: 0, desired_bearing_deg: 120}
  - {id: DEP150, role: departure, type: A320, entry_step: 0, desired_bearing_deg: 150}
  - {id: DEP180, role: departure, type: A320, entry_step: 0, desired_bearing_deg: 180}
  - {id: DEP210, role: departure, type: A320, entry_step: 0, desired_bearing_deg: 210}
  - {id: DEP240, role: departure, type: A320, entry_step: 0, desired_bearing_deg: 240}
  - {id: DEP270, role: departure, type: A320, entry_step: 0, desired_bearing_deg: 270}
  - {id: DEP300, role: departure, type: A320, entry_step: 0, desired_bearing_deg: 300}
  - {id: DEP330, role: departure, type: A320, entry_step: 0, desired_bearing_deg: 330}
