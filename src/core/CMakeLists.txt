# Pure model, optimiser and simulator: no DDS, no CUDA, no I/O (ARCHITECTURE "Layers").
add_library(tma_core STATIC
  airport.cpp
  closed_loop.cpp
  cpu_backend.cpp
  entry_states.cpp
  mpc_controller.cpp
  performance.cpp
  smc_optimiser.cpp
  smc_problem.cpp
  thread_pool.cpp
)
target_include_directories(tma_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(tma_core PRIVATE ${TMA_WARNINGS})
target_link_libraries(tma_core PUBLIC Threads::Threads)
