# tma-study (issue 16 part 4): the window choice on synthetic concurrency with a known
# answer, the totals against their per-flight rows, and the whole study end to end on a tiny
# CSV data set the test writes.
tma_add_test(test_study_windows SOURCES study_windows_test.cpp LIBS tma_adapters_refly)
if(TARGET tma_study_run)
  tma_add_test(test_study_run SOURCES progress_bar_test.cpp study_totals_test.cpp study_run_test.cpp LIBS tma_study_run)
endif()
