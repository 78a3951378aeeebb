find_package(Catch2 REQUIRED)
include(Catch)
add_executable(grit_tests
  main.cpp
  unit/granular/TestClumpTemplate.cpp
  unit/granular/TestHertzImpact.cpp
  unit/granular/TestObliqueImpact.cpp
  unit/granular/TestSphereOnPlane.cpp
  unit/granular/TestJkr.cpp
  unit/granular/TestClumpMotion.cpp
  unit/granular/TestConservation.cpp
  unit/granular/TestHistory.cpp
  unit/granular/TestDeterminism.cpp
  unit/granular/TestNeighborGrid.cpp
  unit/granular/TestMaterial.cpp
)
target_include_directories(grit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grit_tests PRIVATE grit_plugins Catch2::Catch2)
catch_discover_tests(grit_tests)
