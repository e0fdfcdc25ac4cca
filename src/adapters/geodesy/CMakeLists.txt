# WGS-84 <-> local frame about the airport reference point (SPEC C1), with GeographicLib.
# Debian ships FindGeographicLib.cmake outside CMake's module path, so look the library up
# directly and wrap it in an imported target.
find_library(TMA_GEOGRAPHICLIB_LIBRARY NAMES GeographicLib REQUIRED)
find_path(TMA_GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/LocalCartesian.hpp REQUIRED)
if(NOT TARGET tma::GeographicLib)
  add_library(tma::GeographicLib UNKNOWN IMPORTED GLOBAL)
  set_target_properties(tma::GeographicLib PROPERTIES
    IMPORTED_LOCATION "${TMA_GEOGRAPHICLIB_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${TMA_GEOGRAPHICLIB_INCLUDE_DIR}")
endif()

add_library(tma_adapters_geodesy STATIC
  local_frame.cpp
)
target_include_directories(tma_adapters_geodesy PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(tma_adapters_geodesy PRIVATE ${TMA_WARNINGS})
target_link_libraries(tma_adapters_geodesy PUBLIC tma_core tma::GeographicLib)
