tma_add_test(test_closed_loop SOURCES test_closed_loop.cpp LIBS tma_sim_run)
