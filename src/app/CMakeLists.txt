add_executable(grit main.cpp)
target_link_libraries(grit PRIVATE grit_plugins)
