# A forecast westerly (blowing towards the east, u > 0) that strengthens with height, with
# the report's forecast-error field on top.
kind: correlated
nominal:
  kind: layers
  layers:
    - {altitude_m: 0, u_mps: 5.0, v_mps: 1.0}
    - {altitude_m: 3000, u_mps: 12.0, v_mps: 2.0}
    - {altitude_m: 10000, u_mps: 25.0, v_mps: 0.0}
