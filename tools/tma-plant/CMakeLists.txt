if(NOT TMA_DDS)
  return()
endif()
find_package(CLI11 REQUIRED)
add_executable(tma-plant main.cpp advisory_inbox.cpp plant_link.cpp plant_run.cpp plant_setup.cpp)
target_compile_options(tma-plant PRIVATE ${TMA_WARNINGS})
# dds_cli.hpp (header only): the DDS options it shares with tma-replay.
target_include_directories(tma-plant PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/tools/dataset-cli)
target_link_libraries(tma-plant PRIVATE tma_service tma_adapters_geodesy tma_adapters_output CLI11::CLI11)
