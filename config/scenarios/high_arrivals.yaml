# Single arrivals that enter San Francisco's 50 km TMA high, as recorded arrivals there do
# (2,300-4,900 m at the boundary on 2020-03-02, where the model's idle profile is at about
# 1,500 m): from the north (beside the final approach), the south-east (the final approach's
# side, off the axis), the south-west and the north-west (behind the runway), landing on
# 28L (final approach course 298 deg, from the south-east), and one straight in on the
# extended centreline as the recorded arrivals over the bay fly, on the recorded 3-degree
# path and 250 kt, where no stretch along the axis is possible. Each must lose the height on
# a stretched path (flow_field: stretch_max_m) or with the speed brakes (envelope:
# arrival_speed_brake_max), not in loops near the runway.
name: high-arrivals
airport: ../airports/ksfo.yaml
solver: ../solver/test.yaml
independent: true
max_steps: 200
wind: {kind: correlated}
aircraft:
  - {id: ARR000H, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 0, entry_altitude_m: 3000}
  - {id: ARR150H, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 150, entry_altitude_m: 2500}
  - {id: ARR225H, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 225, entry_altitude_m: 3000}
  - {id: ARR300H, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 300, entry_altitude_m: 3500}
  - {id: ARR118H, role: arrival, type: A320, entry_step: 0, entry_bearing_deg: 118, entry_altitude_m: 2600}
