# The advisory service: unit tests without DDS, and integration tests that run tma-advisord
# and tma-plant as real processes over Fast DDS on loopback (each test its own domain id).
if(NOT TMA_DDS)
  return()
endif()
tma_add_test(test_service_units
  SOURCES test_traffic_picture.cpp test_picture_sources.cpp test_update_clock.cpp test_fallbacks.cpp test_service_config.cpp
          test_common_instant.cpp
  LIBS tma_service)

set(TMA_SERVICE_IT_DEFS TMA_ADVISORD_EXE="$<TARGET_FILE:tma-advisord>" TMA_PLANT_EXE="$<TARGET_FILE:tma-plant>")
tma_add_test(test_service_dds_loop SOURCES test_closed_loop_dds.cpp LIBS tma_service tma_sim_run)
tma_add_test(test_service_dds_robustness SOURCES test_service_robustness.cpp LIBS tma_service)
tma_add_test(test_service_dds_bad_sources SOURCES test_bad_sources_dds.cpp LIBS tma_service)
foreach(t test_service_dds_loop test_service_dds_robustness test_service_dds_bad_sources)
  target_compile_definitions(${t} PRIVATE ${TMA_SERVICE_IT_DEFS})
  target_include_directories(${t} PRIVATE ${CMAKE_SOURCE_DIR}/tests/dds)
  add_dependencies(${t} tma-advisord tma-plant)
endforeach()

# DDS-Security (issue 20 item 4): scripts/dds-security.sh makes the material in a temp folder.
tma_add_test(test_service_dds_security SOURCES test_security_dds.cpp LIBS tma_service)
target_compile_definitions(test_service_dds_security PRIVATE ${TMA_SERVICE_IT_DEFS})
target_include_directories(test_service_dds_security PRIVATE ${CMAKE_SOURCE_DIR}/tests/dds)
add_dependencies(test_service_dds_security tma-advisord tma-plant)
