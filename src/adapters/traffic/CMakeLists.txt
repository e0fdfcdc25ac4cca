# Recorded traffic: readers (SFO SWIM GeoJSON, CSV, JSON records), track cleaning, TMA
# clipping, resampling, and airports from OurAirports.
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)

add_library(tma_adapters_traffic STATIC
  core_conversion.cpp
  csv_format_spec.cpp
  csv_line.cpp
  csv_table.cpp
  csv_track_reader.cpp
  dataset.cpp
  file_text.cpp
  jump_filter.cpp
  json_record_scanner.cpp
  json_records_reader.cpp
  kinematics.cpp
  localise.cpp
  measured_flight.cpp
  measured_track.cpp
  number_text.cpp
  ourairports.cpp
  passage_csv.cpp
  passage_window.cpp
  recorded_traffic.cpp
  rejection_log.cpp
  resample.cpp
  role_inference.cpp
  sfo_swim_approach.cpp
  sfo_swim_reader.cpp
  swim_altitude.cpp
  swim_geojson.cpp
  time_order.cpp
  tma_clip.cpp
  track.cpp
  track_builder.cpp
  track_cleaner.cpp
  track_interpolation.cpp
  utc_time.cpp
)
target_include_directories(tma_adapters_traffic PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(tma_adapters_traffic PRIVATE ${TMA_WARNINGS})
target_link_libraries(tma_adapters_traffic
  PUBLIC tma_core tma_adapters_geodesy
  PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB)
