# tma-replay: the replay's logic without DDS (plan, schedule, summary, the shadow-mode airport),
# and the tool over Fast DDS on loopback (each test its own domain id, 141-145): a replayed
# hour reproduces the cleaned states; tma-advisord in shadow mode advises every aircraft.
tma_add_test(test_replay_units
  SOURCES ksfo_airport_test.cpp replay_plan_test.cpp replay_schedule_test.cpp replay_summary_test.cpp
  LIBS tma_adapters_replay tma_adapters_config)

if(NOT TMA_DDS OR NOT TMA_BUILD_TOOLS)
  return()
endif()
tma_add_test(test_replay_dds
  SOURCES replay_feed_test.cpp
  LIBS tma_adapters_dds tma_adapters_traffic)
tma_add_test(test_replay_shadow
  SOURCES shadow_mode_test.cpp
  LIBS tma_adapters_dds tma_adapters_replay)
foreach(t test_replay_dds test_replay_shadow)
  target_compile_definitions(${t} PRIVATE
    TMA_REPLAY_EXE="$<TARGET_FILE:tma-replay>" TMA_ADVISORD_EXE="$<TARGET_FILE:tma-advisord>")
  target_include_directories(${t} PRIVATE ${CMAKE_SOURCE_DIR}/tests/dds ${CMAKE_SOURCE_DIR}/tests/service)
  add_dependencies(${t} tma-replay tma-advisord)
endforeach()
