# tma-refly: a recorded UTC window re-flown in closed loop, each flight's simulated fuel set
# against the recorded estimates F_1 and F_2 (issue 16 part 3).
find_package(CLI11 REQUIRED)
# The run and its options as a library, so tests and tma-study can drive it without a process.
add_library(tma_refly_run STATIC refly_cli.cpp refly_run.cpp refly_table.cpp)
target_include_directories(tma_refly_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
target_compile_options(tma_refly_run PRIVATE ${TMA_WARNINGS})
target_link_libraries(tma_refly_run PUBLIC tma_sim_run tma_adapters_refly tma_adapters_traffic tma_adapters_config
                      tma_adapters_output tma_adapters_performance tma_core tma_dataset_cli CLI11::CLI11)

add_executable(tma-refly main.cpp)
target_compile_options(tma-refly PRIVATE ${TMA_WARNINGS})
target_link_libraries(tma-refly PRIVATE tma_refly_run CLI11::CLI11)
