# The DEM engine. It must build and be tested without Bullet or assimp.
add_library(grit_granular STATIC
  Material.cpp ClumpTemplate.cpp ParticleStore.cpp PluginSettings.cpp PluginLibrary.cpp ContactModelRegistry.cpp
  NeighborGrid.cpp ContactList.cpp Wall.cpp Integrator.cpp ActiveRegion.cpp World.cpp MeshWall.cpp BedFill.cpp Gemm.cpp SurfaceMap.cpp)
target_link_libraries(grit_granular PUBLIC grit_core ${CMAKE_DL_LIBS})
# The plugin ABI's C header (include/grit/Plugin.h), which the registries implement.
target_include_directories(grit_granular PUBLIC ${PROJECT_SOURCE_DIR}/include)
