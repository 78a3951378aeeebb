# Particle-mesh contacts and the DEM <-> rigid-body exchange. Granular side only: no Bullet here.
add_library(grit_coupling STATIC MeshWall.cpp)
target_link_libraries(grit_coupling PUBLIC grit_granular)
