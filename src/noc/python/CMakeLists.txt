# The Python package `noc`: the pybind11 extension noc._noc over noc::noc, its pure-Python part
# (noc/__init__.py re-exports the extension, noc/__main__.py runs `python3 -m noc`) and its type
# stubs (noc/_noc.pyi, noc/py.typed). Laid out as the installed package in <build>/python/noc/
# (the folder tests put on PYTHONPATH, and what pyproject.toml's backend packs into a wheel), and
# installed into lib/pythonX.Y/site-packages/noc of the prefix.
pybind11_add_module(noc_python MODULE NO_EXTRAS
  module.cpp
  devices.cpp
  pack_binding.cpp
  work_binding.cpp
  feedback_binding.cpp
  atlas_binding.cpp)
set(NOC_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/noc)
set_target_properties(noc_python PROPERTIES OUTPUT_NAME _noc
  LIBRARY_OUTPUT_DIRECTORY ${NOC_PYTHON_PACKAGE_DIR})
target_link_libraries(noc_python PRIVATE noc_api noc_atlas)
target_compile_options(noc_python PRIVATE ${NOC_WARNINGS})
# The package's other files, copied beside the extension (CMake re-copies one that changes).
set(NOC_PYTHON_FILES __init__.py __main__.py _noc.pyi py.typed)
foreach(f ${NOC_PYTHON_FILES})
  configure_file(noc/${f} ${NOC_PYTHON_PACKAGE_DIR}/${f} COPYONLY)
endforeach()
set(NOC_PYTHON_INSTALL_DIR
  lib/python${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR}/site-packages CACHE STRING
  "Where the Python package is installed, relative to the prefix")
set(NOC_PYTHON_EXECUTABLE ${PYTHON_EXECUTABLE} CACHE INTERNAL "The Python the module is for")
# A shared build's module finds noc's libraries relative to itself (a prefix can move).
file(RELATIVE_PATH NOC_PY_TO_LIB ${CMAKE_INSTALL_PREFIX}/${NOC_PYTHON_INSTALL_DIR}/noc
  ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(noc_python PROPERTIES INSTALL_RPATH "$ORIGIN/${NOC_PY_TO_LIB}")
install(TARGETS noc_python LIBRARY DESTINATION ${NOC_PYTHON_INSTALL_DIR}/noc)
list(TRANSFORM NOC_PYTHON_FILES PREPEND noc/)
install(FILES ${NOC_PYTHON_FILES} DESTINATION ${NOC_PYTHON_INSTALL_DIR}/noc)
