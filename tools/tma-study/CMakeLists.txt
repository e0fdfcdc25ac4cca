# tma-study: the report's fuel study on a recorded day (issue 16 part 4): windows chosen
# from the day's concurrency, each re-flown by tma-refly's run, tables, totals and pictures.
# The run as a library, so tests can drive it without a process.
find_package(CLI11 REQUIRED)
add_library(tma_study_run STATIC
  chart_frame.cpp
  concurrency_plot.cpp
  fuel_bars.cpp
  outlier_plan.cpp
  progress_bar.cpp
  study_run.cpp
  study_totals.cpp
  utc_span.cpp
  worst_flights.cpp
)
target_include_directories(tma_study_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
target_compile_options(tma_study_run PRIVATE ${TMA_WARNINGS})
target_link_libraries(tma_study_run PUBLIC tma_refly_run tma_plot_render tma_adapters_refly)

add_executable(tma-study main.cpp)
target_compile_options(tma-study PRIVATE ${TMA_WARNINGS})
target_link_libraries(tma-study PRIVATE tma_study_run CLI11::CLI11)
