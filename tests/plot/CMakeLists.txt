# Renders tma-plot's pictures through its library; needs the tools.
if(TARGET tma_plot_render)
  tma_add_test(test_plot SOURCES test_plot.cpp LIBS tma_plot_render)
endif()
