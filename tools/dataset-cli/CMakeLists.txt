# The command-line options of a recorded data set, shared by tma-tracks and tma-replay; the
# solver overrides (solver_cli) and a states source's DDS options (dds_cli.hpp, header only).
find_package(CLI11 REQUIRED)
add_library(tma_dataset_cli STATIC dataset_cli.cpp solver_cli.cpp)
target_include_directories(tma_dataset_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(tma_dataset_cli PRIVATE ${TMA_WARNINGS})
target_link_libraries(tma_dataset_cli PUBLIC tma_adapters_traffic tma_adapters_config CLI11::CLI11)
