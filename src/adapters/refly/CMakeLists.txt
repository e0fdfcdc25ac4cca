# Re-flying a recorded window (issue 16 part 3): the TMA passages active in a UTC window as
# a closed-loop scenario (entry states, steps, runways in use), the recorded segment each
# simulated flight is compared with, and the scenario as YAML for tma-sim / tma-plot. Pure
# conversion, no middleware. A day's concurrency and the study's windows chosen from it
# (issue 16 part 4).
add_library(tma_adapters_refly STATIC
  concurrency.cpp
  refly_scenario.cpp
  runway_use.cpp
  scenario_yaml.cpp
  study_windows.cpp
)
target_include_directories(tma_adapters_refly PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(tma_adapters_refly PRIVATE ${TMA_WARNINGS})
target_link_libraries(tma_adapters_refly PUBLIC tma_core tma_adapters_traffic tma_adapters_performance)
