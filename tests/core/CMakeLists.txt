tma_add_test(test_core
  SOURCES
    test_air_track.cpp
    test_angles.cpp
    test_constraints.cpp
    test_costs.cpp
    test_determinism.cpp
    test_dynamics.cpp
    test_flow_field.cpp
    test_flight_quality.cpp
    test_intercept_field.cpp
    test_approach_profile.cpp
    test_infeasible.cpp
    test_optimiser.cpp
    test_plant_release.cpp
    test_reference_flight.cpp
    test_resampling.cpp
  LIBS tma_core)
