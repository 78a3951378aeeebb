add_executable(grit main.cpp WheelCommand.cpp)
target_link_libraries(grit PRIVATE grit_plugins grit_driver_plugins)
target_compile_definitions(grit PRIVATE GRIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
