find_package(CLI11 REQUIRED)
# The sample list and the sampler as a library, so tests can drive them without a process.
# The wind file is read by the project's strict config reader (config::load_wind_settings).
add_library(tma_wind_tool STATIC sample_points.cpp wind_sampler.cpp)
target_include_directories(tma_wind_tool PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
target_compile_options(tma_wind_tool PRIVATE ${TMA_WARNINGS})
target_link_libraries(tma_wind_tool PUBLIC tma_core)

add_executable(tma-wind main.cpp)
target_compile_options(tma-wind PRIVATE ${TMA_WARNINGS})
target_link_libraries(tma-wind PRIVATE tma_wind_tool tma_adapters_config CLI11::CLI11)
