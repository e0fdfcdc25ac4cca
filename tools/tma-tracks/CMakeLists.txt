# tma-tracks: which flights of a recorded data set enter the TMA in a time window.
find_package(CLI11 REQUIRED)

add_executable(tma-tracks
  main.cpp
  tracks_options.cpp
)
target_compile_options(tma-tracks PRIVATE ${TMA_WARNINGS})
target_link_libraries(tma-tracks PRIVATE tma_dataset_cli tma_adapters_traffic CLI11::CLI11)
