# Aircraft performance files (OpenAP folder) and the type catalogue with surrogates.
find_package(yaml-cpp REQUIRED)
add_library(tma_adapters_performance STATIC
  csv_table.cpp
  openap_loader.cpp
  performance_catalog.cpp
  yaml_fields.cpp
)
target_include_directories(tma_adapters_performance PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(tma_adapters_performance PRIVATE ${TMA_WARNINGS})
if(TARGET yaml-cpp::yaml-cpp)
  target_link_libraries(tma_adapters_performance PUBLIC tma_core yaml-cpp::yaml-cpp)
else()
  target_link_libraries(tma_adapters_performance PUBLIC tma_core yaml-cpp)
endif()
