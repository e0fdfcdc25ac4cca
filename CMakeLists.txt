cmake_minimum_required(VERSION 3.22)
project(tma_advisor VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TMA_BUILD_TESTS "Build the test suite" ON)
option(TMA_BUILD_TOOLS "Build the command-line tools" ON)
option(TMA_DDS "Build the DDS adapters, service and tools (needs Fast DDS)" OFF)
option(TMA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# Warnings are errors on every target of ours (STYLE 12).
set(TMA_WARNINGS -Wall -Wextra -Werror -Wshadow -Wnon-virtual-dtor -Wold-style-cast)
if(TMA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the tests and examples find the shared real data (read in place, never copied).
set(TMA_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Folder of the shared real data")

find_package(Threads REQUIRED)

add_subdirectory(src/core)
add_subdirectory(src/adapters)
if(TMA_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(TMA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
