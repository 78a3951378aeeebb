find_package(Catch2 REQUIRED)
include(Catch)
add_executable(grit_tests
  main.cpp
  unit/granular/TestClumpTemplate.cpp
  unit/granular/TestHertzImpact.cpp
  unit/granular/TestObliqueImpact.cpp
  unit/granular/TestSphereOnPlane.cpp
)
target_include_directories(grit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grit_tests PRIVATE grit_plugins Catch2::Catch2)
catch_discover_tests(grit_tests)
