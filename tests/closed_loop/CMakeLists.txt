# Drives tma-sim's run library; needs the tools.
if(TARGET tma_sim_run)
  tma_add_test(test_closed_loop SOURCES test_closed_loop.cpp LIBS tma_sim_run)
  tma_add_test(test_report_experiments SOURCES test_report_experiments.cpp LIBS tma_sim_run)
endif()
