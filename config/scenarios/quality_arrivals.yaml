# Four single arrivals for the plan-quality test (tests/closed_loop): straight in on the
# runway axis (090), from the side of the final approach (030), abeam the runway (180) and
# from behind it (270), each alone, in the correlated wind.
name: quality-arrivals
airport: ../airports/report_tma.yaml
solver: ../solver/test.yaml
independent: true
max_steps: 120
wind: {kind: correlated}
aircraft:
  - {id: ARR030, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 30}
  - {id: ARR090, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 90}
  - {id: ARR180, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 180}
  - {id: ARR270, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 270}
