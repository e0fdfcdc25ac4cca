# OpenAP loader, type catalogue with surrogates, and the fuel validation against a QAR flight.
tma_add_test(test_performance
  SOURCES
    test_openap_loader.cpp
    test_openap_errors.cpp
    test_performance_catalog.cpp
    test_fuel_validation.cpp
  LIBS tma_adapters_performance tma_core)
