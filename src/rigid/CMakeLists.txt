# The only code that includes Bullet or assimp.
find_package(assimp REQUIRED)
find_package(Bullet REQUIRED)
add_library(grit_rigid STATIC MeshImport.cpp MeshMass.cpp RigidWorld.cpp)
target_include_directories(grit_rigid SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(grit_rigid PUBLIC grit_core PRIVATE assimp::assimp ${BULLET_LIBRARIES})
