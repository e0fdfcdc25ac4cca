# A forecast westerly (blowing towards the east, u > 0) that strengthens with height, with
# the report's forecast-error field on top.
wind:
  kind: correlated
  nominal:
    kind: layers
    layers:                 # [altitude_m, u_mps, v_mps]
      - [0, 5.0, 1.0]
      - [3000, 12.0, 2.0]
      - [10000, 25.0, 0.0]
