# The controller display (issue 19): frames, JSON, the event fan-out and the HTTP server
# without a browser; and the page in headless Chromium (label "browser").
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
tma_add_test(test_display_frames SOURCES test_display_frames.cpp LIBS tma_adapters_display)
tma_add_test(test_display_server SOURCES test_display_server.cpp LIBS tma_adapters_display PkgConfig::HTTPLIB)

# The browser test needs the tool (built with DDS) and runs node; ctest -L browser picks it.
if(TARGET tma-display)
  add_executable(test_display_browser test_display_browser.cpp)
  target_compile_options(test_display_browser PRIVATE ${TMA_WARNINGS})
  target_compile_definitions(test_display_browser PRIVATE
    TMA_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    TMA_DISPLAY_BIN="$<TARGET_FILE:tma-display>"
    TMA_ADVISORD_BIN="$<TARGET_FILE:tma-advisord>"
    TMA_PLANT_BIN="$<TARGET_FILE:tma-plant>"
    TMA_BROWSER_OUT="${CMAKE_CURRENT_BINARY_DIR}/browser")
  target_link_libraries(test_display_browser PRIVATE GTest::gtest GTest::gtest_main)
  add_dependencies(test_display_browser tma-display tma-advisord tma-plant)
  gtest_discover_tests(test_display_browser DISCOVERY_TIMEOUT 60 PROPERTIES LABELS browser TIMEOUT 120)
endif()

# The live feed's book (tools/tma-display): DDS messages in core terms, no middleware.
tma_add_test(test_display_live_book
  SOURCES test_live_book.cpp ${CMAKE_SOURCE_DIR}/tools/tma-display/live_book.cpp
  LIBS tma_adapters_display)
target_include_directories(test_display_live_book PRIVATE ${CMAKE_SOURCE_DIR}/tools/tma-display)
