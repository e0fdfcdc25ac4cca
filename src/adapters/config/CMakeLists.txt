find_package(yaml-cpp REQUIRED)
add_library(tma_adapters_config STATIC
  airport_config.cpp
  config_node.cpp
  default_file.cpp
  scenario_config.cpp
  scenario_problem.cpp
  solver_config.cpp
  wind_config.cpp
)
target_include_directories(tma_adapters_config PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(tma_adapters_config PRIVATE ${TMA_WARNINGS})
# yaml-cpp 0.7 (Debian 12) exports `yaml-cpp`, 0.8 (the GPU machine) `yaml-cpp::yaml-cpp`.
if(TARGET yaml-cpp::yaml-cpp)
  target_link_libraries(tma_adapters_config PUBLIC tma_core yaml-cpp::yaml-cpp)
else()
  target_link_libraries(tma_adapters_config PUBLIC tma_core yaml-cpp)
endif()
