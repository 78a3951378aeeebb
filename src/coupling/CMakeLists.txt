# Particle-mesh contacts (granular side only) and the DEM <-> Bullet exchange of the wheel rig.
add_library(grit_coupling STATIC MeshWall.cpp WheelRig.cpp BodyCoupling.cpp)
target_link_libraries(grit_coupling PUBLIC grit_granular grit_rigid)
