add_library(grit_core STATIC Log.cpp Hash.cpp NumberText.cpp Parallel.cpp Stop.cpp)
target_include_directories(grit_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(grit_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
