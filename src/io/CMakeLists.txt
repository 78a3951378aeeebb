# HDF5 results, beds and checkpoints.
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Git QUIET)
set(GRIT_COMMIT "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    OUTPUT_VARIABLE GRIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT GRIT_COMMIT)
    set(GRIT_COMMIT "unknown")
  endif()
endif()
add_library(grit_io STATIC H5.cpp BedFile.cpp ResultFile.cpp Checkpoint.cpp)
target_include_directories(grit_io PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(grit_io PUBLIC grit_granular ${HDF5_C_LIBRARIES})
set_source_files_properties(ResultFile.cpp PROPERTIES COMPILE_DEFINITIONS
  "GRIT_VERSION_TEXT=\"${PROJECT_VERSION}\";GRIT_GIT_COMMIT=\"${GRIT_COMMIT}\"")
