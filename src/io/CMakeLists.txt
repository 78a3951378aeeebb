# HDF5 results, beds and checkpoints.
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Git QUIET)
# The commit results and checkpoints record, found at every build (src/io/CommitId.cmake).
set(GRIT_COMMIT_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/GritCommit.h)
add_custom_target(grit_commit_id
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${GRIT_COMMIT_HEADER} -DGIT=${GIT_EXECUTABLE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/CommitId.cmake
  BYPRODUCTS ${GRIT_COMMIT_HEADER}
  COMMENT "" VERBATIM)
add_library(grit_io STATIC H5.cpp BedFile.cpp ResultFile.cpp Checkpoint.cpp OutputLock.cpp Units.cpp)
add_dependencies(grit_io grit_commit_id)
target_include_directories(grit_io PUBLIC ${HDF5_INCLUDE_DIRS})
target_include_directories(grit_io PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(grit_io PUBLIC grit_granular ${HDF5_C_LIBRARIES})
set_source_files_properties(ResultFile.cpp PROPERTIES COMPILE_DEFINITIONS "GRIT_VERSION_TEXT=\"${PROJECT_VERSION}\"")
