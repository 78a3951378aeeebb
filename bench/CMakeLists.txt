add_executable(grit_bench grit_bench.cpp BedIo.cpp)
target_include_directories(grit_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grit_bench PRIVATE grit_plugins)
