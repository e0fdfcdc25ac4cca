find_package(nlohmann_json 3 REQUIRED)
add_library(tma_adapters_output STATIC sim_report.cpp sim_report_reader.cpp)
target_include_directories(tma_adapters_output PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(tma_adapters_output PRIVATE ${TMA_WARNINGS})
# The reader of trajectory.csv uses the performance part's strict CSV table.
target_link_libraries(tma_adapters_output PUBLIC tma_core nlohmann_json::nlohmann_json PRIVATE tma_adapters_performance)
