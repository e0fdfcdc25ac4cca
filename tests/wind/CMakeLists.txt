# The wind model: interpolation, nominal wind, covariance and its factor, the statistics of
# sampled fields against the model, the plant's persistent truth realisation, and the
# rollout's use of the wind.
tma_add_test(test_wind
  SOURCES
    test_wind_grid.cpp
    test_wind_nominal.cpp
    test_wind_covariance.cpp
    test_wind_statistics.cpp
    test_wind_truth.cpp
    test_wind_rollout.cpp
  LIBS tma_core)

# The committed wind files (read by the project's config reader), and tma-wind's sample
# lists and sampler (built with the tools).
if(TARGET tma_wind_tool)
  tma_add_test(test_wind_tool
    SOURCES test_wind_examples.cpp test_wind_samples.cpp
    LIBS tma_wind_tool tma_adapters_config)
endif()
