# cmake --install: bin/grit, lib/libgrit.so, include/grit/*.h, lib/cmake/grit (find_package(grit)),
# share/grit (meshes, scenes). Versions 0.x promise compatibility within a minor version only.
include(CMakePackageConfigHelpers)
install(TARGETS grit_library grit_plugin_api EXPORT gritTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS grit RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/grit DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_BINARY_DIR}/include/grit/Version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/grit)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/meshes ${PROJECT_SOURCE_DIR}/scenes DESTINATION ${CMAKE_INSTALL_DATADIR}/grit
  PATTERN "*.h5" EXCLUDE)
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/CITATION.cff DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/grit)
install(EXPORT gritTargets NAMESPACE grit:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/grit)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/gritConfig.cmake.in
  ${PROJECT_BINARY_DIR}/gritConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/grit
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/gritConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/gritConfig.cmake ${PROJECT_BINARY_DIR}/gritConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/grit)
