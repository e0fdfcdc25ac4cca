# Fuzz targets (issue 20): one library that the suite's corpus test and, with TMA_FUZZ
# (clang), the libFuzzer executables share (scripts/fuzz.sh builds and runs those).
add_library(tma_fuzz_targets STATIC fuzz_targets.cpp)
target_compile_options(tma_fuzz_targets PRIVATE ${TMA_WARNINGS})
target_include_directories(tma_fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tma_fuzz_targets PUBLIC tma_adapters_traffic tma_adapters_config)
set(fuzz_targets traffic_text swim_flight solver_yaml airport_yaml)
if(TMA_DDS)  # the DDS sample target needs the generated types and the service's checks
  target_compile_definitions(tma_fuzz_targets PUBLIC TMA_FUZZ_DDS)
  target_link_libraries(tma_fuzz_targets PUBLIC tma_service tma_adapters_dds_conversion)
  list(APPEND fuzz_targets state_sample)
endif()

tma_add_test(test_fuzz_corpus SOURCES test_fuzz_corpus.cpp LIBS tma_fuzz_targets)

if(TMA_FUZZ)
  foreach(target ${fuzz_targets})
    add_executable(fuzz_${target} fuzz_main.cpp)
    target_compile_options(fuzz_${target} PRIVATE ${TMA_WARNINGS})
    target_compile_definitions(fuzz_${target} PRIVATE TMA_FUZZ_TARGET=${target})
    target_link_libraries(fuzz_${target} PRIVATE tma_fuzz_targets)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
