find_package(GTest REQUIRED)
include(GoogleTest)

# tma_add_test(<name> SOURCES ... LIBS ...): one gtest executable, each test registered with ctest.
function(tma_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_compile_options(${name} PRIVATE ${TMA_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    TMA_SHARED_DATA_DIR="${TMA_SHARED_DATA_DIR}"
    TMA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  # 20 minutes: the longest test (the mixed scenario on 10 seeds) takes 3 to 9 on 2 cores;
  # a hung DDS test then fails instead of stalling the whole run.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)
endfunction()

# One folder per area of the code.
file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  get_filename_component(area ${dir} NAME)
  if(TMA_GPU_ONLY AND NOT (area STREQUAL "core" OR area STREQUAL "gpu"))
    continue()
  endif()
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
