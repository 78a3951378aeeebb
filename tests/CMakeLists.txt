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
  unit/granular/TestPluginLoading.cpp
  unit/rigid/TestMeshImport.cpp
  unit/rigid/TestRigidWorld.cpp
  unit/coupling/TestMeshWall.cpp
  unit/coupling/TestWheelRig.cpp
)
target_include_directories(grit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grit_tests PRIVATE grit_plugins grit_driver_plugins grit_rigid grit_coupling Catch2::Catch2)
target_compile_definitions(grit_tests PRIVATE GRIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The test plugin resolves grit's symbols from the test executable, which exports them.
add_library(grit_test_plugin MODULE plugins/LinearSpringPlugin.cpp)
target_link_libraries(grit_test_plugin PRIVATE Eigen3::Eigen)
target_include_directories(grit_test_plugin PRIVATE ${PROJECT_SOURCE_DIR}/src)
set_target_properties(grit_tests PROPERTIES ENABLE_EXPORTS ON)
add_dependencies(grit_tests grit_test_plugin)
target_compile_definitions(grit_tests PRIVATE GRIT_TEST_PLUGIN_PATH="$<TARGET_FILE:grit_test_plugin>")
catch_discover_tests(grit_tests)
