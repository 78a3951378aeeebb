# Scene files (yaml-cpp) and what builds and runs them.
find_package(yaml-cpp REQUIRED)
add_library(grit_scene STATIC SceneTree.cpp SceneReader.cpp Scene.cpp SceneBuild.cpp BedFactory.cpp Simulation.cpp
  Results.cpp Track.cpp RunEstimate.cpp)
target_link_libraries(grit_scene PUBLIC grit_io grit_coupling grit_plugins grit_driver_plugins yaml-cpp)
