# tma-fuel: fuel estimates 1, 2 and 3 of every recorded flight's TMA passage.
find_package(CLI11 REQUIRED)
add_executable(tma-fuel main.cpp fuel_options.cpp)
target_compile_options(tma-fuel PRIVATE ${TMA_WARNINGS})
target_include_directories(tma-fuel PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tma-fuel PRIVATE tma_dataset_cli tma_adapters_traffic tma_adapters_performance tma_core
                      CLI11::CLI11)
