find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# The pictures as a library, so tests can render without a process.
add_library(tma_plot_render STATIC
  axis_ticks.cpp
  canvas.cpp
  label_placer.cpp
  markers.cpp
  plan_labels.cpp
  plan_panel.cpp
  plan_shapes.cpp
  plan_view.cpp
  plot_input.cpp
  plot_run.cpp
  plot_text.cpp
  profile_view.cpp
  streamlines.cpp
  track_geometry.cpp
)
target_include_directories(tma_plot_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
target_compile_options(tma_plot_render PRIVATE ${TMA_WARNINGS})
target_link_libraries(tma_plot_render PUBLIC tma_core tma_adapters_config tma_adapters_output tma_adapters_performance PkgConfig::CAIRO)

add_executable(tma-plot main.cpp)
target_compile_options(tma-plot PRIVATE ${TMA_WARNINGS})
target_link_libraries(tma-plot PRIVATE tma_plot_render CLI11::CLI11)
