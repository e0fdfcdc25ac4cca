# Replay of recorded traffic, without any middleware: which flights and samples a replay of a
# time window publishes, in which order and when, and its summary. tma-replay puts it on DDS.
add_library(tma_adapters_replay STATIC
  replay_ids.cpp
  replay_masses.cpp
  replay_plan.cpp
  replay_schedule.cpp
  replay_summary.cpp
)
target_include_directories(tma_adapters_replay PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(tma_adapters_replay PRIVATE ${TMA_WARNINGS})
target_link_libraries(tma_adapters_replay PUBLIC tma_core tma_adapters_traffic tma_adapters_performance)
