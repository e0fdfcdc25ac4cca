# Recorded traffic and geodesy. The SFO day is its own binary: its suite parses the day once
# per process, and ctest runs each test in its own process.
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)

tma_add_test(traffic_unit_tests
  SOURCES
    airport_test.cpp
    cleaning_test.cpp
    clip_resample_test.cpp
    corrupt_input_test.cpp
    geodesy_test.cpp
    measured_flight_test.cpp
    parsing_test.cpp
    recordings_test.cpp
    temp_dir.cpp
    test_tracks.cpp
  LIBS tma_adapters_traffic tma_adapters_geodesy nlohmann_json::nlohmann_json ZLIB::ZLIB)

tma_add_test(traffic_sfo_day_tests
  SOURCES
    sfo_day_test.cpp
    sfo_independent_count.cpp
  LIBS tma_adapters_traffic tma_adapters_geodesy nlohmann_json::nlohmann_json)
