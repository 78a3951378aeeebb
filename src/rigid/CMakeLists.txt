# The only code that includes Bullet or assimp.
find_package(assimp REQUIRED)
add_library(grit_rigid STATIC MeshImport.cpp)
target_link_libraries(grit_rigid PUBLIC grit_core PRIVATE assimp::assimp)
