find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
# The simulation run as a library, so tests can drive it without a process.
add_library(tma_sim_run STATIC sim_run.cpp)
target_include_directories(tma_sim_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
target_compile_options(tma_sim_run PRIVATE ${TMA_WARNINGS})
target_link_libraries(tma_sim_run PUBLIC tma_core tma_adapters_config tma_adapters_output tma_adapters_performance tma_backends spdlog::spdlog)

add_executable(tma-sim main.cpp)
target_compile_options(tma-sim PRIVATE ${TMA_WARNINGS})
target_link_libraries(tma-sim PRIVATE tma_sim_run tma_dataset_cli CLI11::CLI11)
