# DDS adapter: converters (no middleware traffic) and real Fast DDS endpoints on loopback.
if(NOT TMA_DDS)
  return()
endif()
tma_add_test(test_dds_conversion SOURCES test_conversion.cpp LIBS tma_adapters_dds_conversion)
tma_add_test(test_dds_endpoints SOURCES test_endpoints.cpp LIBS tma_adapters_dds)
