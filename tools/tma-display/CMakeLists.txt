if(NOT TMA_DDS)
  return()
endif()
find_package(CLI11 REQUIRED)

# The page, embedded: every file of web/ becomes a string in web_assets.hpp (build tree).
file(GLOB TMA_DISPLAY_WEB CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*)
set(TMA_DISPLAY_ASSETS ${CMAKE_CURRENT_BINARY_DIR}/generated/web_assets.hpp)
add_custom_command(
  OUTPUT ${TMA_DISPLAY_ASSETS}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND ${CMAKE_COMMAND} "-DOUT=${TMA_DISPLAY_ASSETS}" "-DFILES=${TMA_DISPLAY_WEB}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  DEPENDS ${TMA_DISPLAY_WEB} ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  COMMENT "tma-display: embedding web/"
  VERBATIM)

add_executable(tma-display main.cpp display_options.cpp live_book.cpp live_feed.cpp playback_feed.cpp ${TMA_DISPLAY_ASSETS})
target_compile_options(tma-display PRIVATE ${TMA_WARNINGS})
target_include_directories(tma-display PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(tma-display PRIVATE tma_adapters_display tma_service tma_adapters_config
                      tma_adapters_performance CLI11::CLI11)
