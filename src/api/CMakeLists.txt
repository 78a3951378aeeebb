# The public library grit::grit (libgrit.so): include/grit/ over the whole engine. Only GRIT_API
# symbols are exported; the private static libraries inside it stay hidden (--exclude-libs).
configure_file(${PROJECT_SOURCE_DIR}/include/grit/Version.h.in ${PROJECT_BINARY_DIR}/include/grit/Version.h @ONLY)
add_library(grit_library SHARED Soil.cpp Library.cpp)
add_library(grit::grit ALIAS grit_library)
set_target_properties(grit_library PROPERTIES
  OUTPUT_NAME grit EXPORT_NAME grit
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_compile_definitions(grit_library PRIVATE GRIT_BUILDING_LIBRARY)
target_compile_features(grit_library PUBLIC cxx_std_17)
target_include_directories(grit_library
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(grit_library PRIVATE grit_app grit_plugins)
target_link_options(grit_library PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)

# Headers only, for contact-model plugins (include/grit/Plugin.h): a plugin links no grit library.
add_library(grit_plugin_api INTERFACE)
add_library(grit::plugin ALIAS grit_plugin_api)
set_target_properties(grit_plugin_api PROPERTIES EXPORT_NAME plugin)
target_include_directories(grit_plugin_api INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
