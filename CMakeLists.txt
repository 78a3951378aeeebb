cmake_minimum_required(VERSION 3.20)
project(grit VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRIT_BUILD_TESTS "Build the Catch2 unit tests" ON)
option(GRIT_BUILD_BENCH "Build the benchmarks" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)

# Warnings on everywhere; -ffp-contract=off keeps results identical whatever the compiler fuses.
add_compile_options(-Wall -Wextra -ffp-contract=off)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-O3)
endif()

add_subdirectory(src/core)
add_subdirectory(src/granular)
add_subdirectory(src/rigid)
add_subdirectory(src/coupling)
add_subdirectory(plugins)
add_subdirectory(src/io)
add_subdirectory(src/scene)
add_subdirectory(src/app)

if(GRIT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(GRIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
