# The Python module `noc` (pybind11) over noc::noc, built as <build>/python/noc.cpython-*.so (the
# folder tests put on PYTHONPATH) and installed into lib/pythonX.Y/site-packages of the prefix.
pybind11_add_module(noc_python MODULE NO_EXTRAS
  module.cpp
  devices.cpp
  pack_binding.cpp
  work_binding.cpp)
set_target_properties(noc_python PROPERTIES OUTPUT_NAME noc
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(noc_python PRIVATE noc_api)
target_compile_options(noc_python PRIVATE ${NOC_WARNINGS})
set(NOC_PYTHON_INSTALL_DIR
  lib/python${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR}/site-packages CACHE STRING
  "Where the Python module is installed, relative to the prefix")
set(NOC_PYTHON_EXECUTABLE ${PYTHON_EXECUTABLE} CACHE INTERNAL "The Python the module is for")
# A shared build's module finds noc's libraries relative to itself (a prefix can move).
file(RELATIVE_PATH NOC_PY_TO_LIB ${CMAKE_INSTALL_PREFIX}/${NOC_PYTHON_INSTALL_DIR}
  ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(noc_python PROPERTIES INSTALL_RPATH "$ORIGIN/${NOC_PY_TO_LIB}")
install(TARGETS noc_python LIBRARY DESTINATION ${NOC_PYTHON_INSTALL_DIR})
