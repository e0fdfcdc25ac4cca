# The advisory service (tma-advisord's body): traffic picture, update clock, deadline-aware
# solve, fallbacks, publication. Built only with DDS (the top level adds this folder when
# TMA_DDS is on); the guard keeps a stray add_subdirectory harmless.
if(NOT TMA_DDS)
  return()
endif()
find_package(spdlog REQUIRED)
add_library(tma_service STATIC
  advisory_builder.cpp
  advisory_service.cpp
  aircraft_types.cpp
  backend_factory.cpp
  common_instant.cpp
  conflict_probe.cpp
  log_text.cpp
  plausibility.cpp
  priority.cpp
  plan_book.cpp
  sample_validation.cpp
  service_config.cpp
  signal_watch.cpp
  source_book.cpp
  source_clock.cpp
  solve_worker.cpp
  traffic_picture.cpp
  update_clock.cpp
)
target_include_directories(tma_service PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(tma_service PRIVATE ${TMA_WARNINGS})
target_link_libraries(tma_service PUBLIC tma_core tma_backends tma_adapters_config tma_adapters_performance tma_adapters_dds
                      spdlog::spdlog Threads::Threads)
