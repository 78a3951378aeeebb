add_library(grit_plugins STATIC BuiltinPlugins.cpp contact/HertzMindlin.cpp contact/HertzMindlinJkr.cpp)
target_include_directories(grit_plugins PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grit_plugins PUBLIC grit_granular)
