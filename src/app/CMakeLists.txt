# The run machinery shared by the grit command and the tests.
add_library(grit_app STATIC Runner.cpp)
target_link_libraries(grit_app PUBLIC grit_scene)
target_include_directories(grit_app PUBLIC ${PROJECT_SOURCE_DIR}/src)

add_executable(grit main.cpp SceneCommands.cpp SettleCommand.cpp WheelCommand.cpp)
target_link_libraries(grit PRIVATE grit_app grit_plugins grit_driver_plugins)
target_compile_definitions(grit PRIVATE GRIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# A plugin library (contact_model.library) resolves grit's symbols (the registry, PluginSettings)
# from the executable that loads it, which exports them (docs/decisions/0003-plugin-symbols.md).
set_target_properties(grit PROPERTIES ENABLE_EXPORTS ON)
