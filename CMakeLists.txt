cmake_minimum_required(VERSION 3.20)
project(grit VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# As a subproject (add_subdirectory, FetchContent) grit leaves its host's build type alone.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRIT_BUILD_TESTS "Build the Catch2 unit tests" ${PROJECT_IS_TOP_LEVEL})
option(GRIT_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(GRIT_WITH_RIGID "Build the rigid-body side (Bullet, assimp), the coupling, scenes and the grit command; OFF builds only the granular engine, its contact models and their tests" ON)
option(GRIT_BUILD_PYTHON "Build the Python module grit (pybind11)" ON)
option(GRIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (tools/sanitize)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)

include(GNUInstallDirs)
# Every library may end up inside the shared libgrit.so, so all code is position-independent; no
# semantic interposition keeps calls between its own functions inlinable, as in an executable.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Warnings on everywhere; -ffp-contract=off keeps results identical whatever the compiler fuses.
# The source folder is not written into the binaries (file names in messages, debug info).
add_compile_options(-Wall -Wextra -ffp-contract=off -fno-semantic-interposition
                    -ffile-prefix-map=${PROJECT_SOURCE_DIR}/=)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-O3)
endif()
if(GRIT_SANITIZE)
  # Every undefined-behaviour finding stops the program, so a test cannot pass over one.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(src/core)
add_subdirectory(src/granular)
if(GRIT_WITH_RIGID)
  add_subdirectory(src/rigid)
  add_subdirectory(src/coupling)
endif()
add_subdirectory(plugins)
if(GRIT_WITH_RIGID)
  add_subdirectory(src/io)
  add_subdirectory(src/scene)
  add_subdirectory(src/app)
  add_subdirectory(src/api)
  if(GRIT_BUILD_PYTHON)
    add_subdirectory(python)
  endif()
endif()

if(GRIT_WITH_RIGID)
  include(cmake/Install.cmake)
endif()

if(GRIT_BUILD_BENCH AND GRIT_WITH_RIGID)
  add_subdirectory(bench)
endif()
if(GRIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
