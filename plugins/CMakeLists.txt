# Built-in plugins. Contact models need only the granular engine; drivers need the coupling layer.
add_library(grit_plugins STATIC BuiltinPlugins.cpp contact/HertzMindlin.cpp contact/HertzMindlinJkr.cpp)
target_include_directories(grit_plugins PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grit_plugins PUBLIC grit_granular)

if(NOT GRIT_WITH_RIGID)
  return()
endif()
add_library(grit_driver_plugins STATIC BuiltinDrivers.cpp driver/ConstantSlip.cpp driver/JointDrivers.cpp)
target_include_directories(grit_driver_plugins PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grit_driver_plugins PUBLIC grit_coupling)
