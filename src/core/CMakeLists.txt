# Pure model, optimiser and simulator: no DDS, no CUDA, no I/O (ARCHITECTURE "Layers").
add_library(tma_core STATIC
  airport.cpp
  closed_loop.cpp
  cpu_backend.cpp
  entry_states.cpp
  flight_quality.cpp
  fuel_estimate_1.cpp
  fuel_estimate_2.cpp
  fuel_estimate_3.cpp
  fuel_step.cpp
  local_linear_smoother.cpp
  reference_flight.cpp
  landing_sequence.cpp
  mpc_controller.cpp
  pchip.cpp
  performance.cpp
  plant.cpp
  smc_optimiser.cpp
  smc_problem.cpp
  separation_culling.cpp
  plan_quality.cpp
  final_selection.cpp
  thread_pool.cpp
  wind_covariance.cpp
  wind_field.cpp
  wind_settings.cpp
  wind_truth.cpp
)
target_include_directories(tma_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(tma_core PRIVATE ${TMA_WARNINGS})
target_link_libraries(tma_core PUBLIC Threads::Threads)
# Eigen only inside .cpp files (the wind's Cholesky factors), never in a public header.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
target_link_libraries(tma_core PRIVATE Eigen3::Eigen)
