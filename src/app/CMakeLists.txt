# The run machinery shared by the grit command and the tests.
add_library(grit_app STATIC Runner.cpp)
target_link_libraries(grit_app PUBLIC grit_scene)
target_include_directories(grit_app PUBLIC ${PROJECT_SOURCE_DIR}/src)

add_executable(grit main.cpp SceneCommands.cpp SettleCommand.cpp SummarizeCommand.cpp WheelCommand.cpp)
target_link_libraries(grit PRIVATE grit_app grit_plugins grit_driver_plugins)
