# The Python module `grit` (pybind11): python/grit/ with the compiled grit/_grit*.so, over the public
# API only. Built into <build>/python (PYTHONPATH for the tests), installed to
# lib/python3/dist-packages/grit.
find_package(Python3 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(grit_python NO_EXTRAS module.cpp)
target_link_libraries(grit_python PRIVATE grit::grit)
set(GRIT_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/grit)
set_target_properties(grit_python PROPERTIES OUTPUT_NAME _grit LIBRARY_OUTPUT_DIRECTORY ${GRIT_PYTHON_DIR}
  INSTALL_RPATH "$ORIGIN/../../..")
configure_file(grit/__init__.py ${GRIT_PYTHON_DIR}/__init__.py COPYONLY)
set(GRIT_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/grit)
install(TARGETS grit_python LIBRARY DESTINATION ${GRIT_PYTHON_INSTALL_DIR})
install(FILES grit/__init__.py DESTINATION ${GRIT_PYTHON_INSTALL_DIR})
