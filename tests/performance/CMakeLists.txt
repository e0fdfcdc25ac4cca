# OpenAP loader, type catalogue with surrogates, and the fuel validation (the model and the
# fuel estimates of a recorded track) against the measured QAR and FDR flights.
tma_add_test(test_performance
  SOURCES
    test_openap_loader.cpp
    test_openap_errors.cpp
    test_performance_catalog.cpp
    test_openap_real_types.cpp
    test_fuel_validation.cpp
    test_fuel_estimates_validation.cpp
  LIBS tma_adapters_performance tma_adapters_traffic tma_core)
