# The controller display (issue 19): frames, JSON, the event fan-out and the HTTP server
# without a browser; and the page in headless Chromium (label "browser").
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
tma_add_test(test_display_frames SOURCES test_display_frames.cpp LIBS tma_adapters_display)
tma_add_test(test_display_server SOURCES test_display_server.cpp LIBS tma_adapters_display PkgConfig::HTTPLIB)
