# Re-flying a recorded window (issue 16 part 3): the scenario of a window against an
# independent count on the shared SFO day, entry states and steps, runway use, the table's
# sums; and, with the tools, a small window flown end to end.
tma_add_test(test_refly_scenario
  SOURCES refly_scenario_test.cpp
  LIBS tma_adapters_refly tma_adapters_config)
if(TARGET tma_refly_run)
  tma_add_test(test_refly_run SOURCES refly_run_test.cpp LIBS tma_refly_run)
endif()
