# The report's low-fuel scenario (section "Low Fuel Scenario"): two arrivals with the same
# distance to go, one with plenty of fuel and one with very little, flown until both have
# landed. They enter together at bearings 60 and 120 deg, mirror images about the runway's
# extended centreline (the guidance is symmetric about it), and meet at the join point on
# the axis, so one must give way. LOWFUEL enters with 200 kg on board (the model's fuel is
# the mass above OEW; alone from here it burns 68 kg, and the report's 12 single arrivals
# burn 107 kg on average, 158 at most), HIGHFUEL with the report's arrival mass (MTOW less
# 80 % of the fuel capacity). No priorities: the report's formulation with no runway
# management decides who goes first. tools/report-experiments/report-experiments flies it
# over 20 optimiser/plant seed pairs.
name: low-fuel-pair
airport: ../airports/report_tma.yaml
solver: ../solver/test.yaml
max_steps: 200
wind: {kind: correlated}  # Lymperopoulos-Lygeros field, report defaults (SPEC E9)
aircraft:
  - {id: LOWFUEL, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 60, entry_fuel_kg: 200}
  - {id: HIGHFUEL, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 120}
