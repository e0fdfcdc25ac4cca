# The controller display's edge (issue 19): frames and their JSON, a finished run played
# back, conflict pairs, the event fan-out and the HTTP server (cpp-httplib, Debian's shared
# build). No DDS here: tools/tma-display subscribes through src/adapters/dds.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json REQUIRED)

add_library(tma_adapters_display STATIC
  conflict_pairs.cpp
  display_json.cpp
  display_server.cpp
  event_hub.cpp
  playback.cpp
)
target_include_directories(tma_adapters_display PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(tma_adapters_display PRIVATE ${TMA_WARNINGS})
target_link_libraries(tma_adapters_display
  PUBLIC tma_core tma_adapters_output nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::HTTPLIB Threads::Threads)
