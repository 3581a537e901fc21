# The installed package beyond the full consumer (consumer_example.cmake): components, pkg-config
# and, with -DSHARED=ON, a shared build installed and run from its prefix.
# The C API is consumed from C through find_package and through pkg-config, and the Python module
# imported from the prefix (-DPYTHON and -DPYTHON_SITE, the install folder, when it is built).
# Every component is also configured and linked alone, through find_package and pkg-config, in
# each mode (check_components), and a word shaped and rendered from the prefix.
#   cmake -DBUILD=<noc build> -DSOURCE=<noc source> -DWORK=<scratch> -DPACK=<a .nocpack>
#         -DFONT=<its font>
#         -DGENERATOR=<generator> [-DSHARED=ON] [-DPYTHON=<python3> -DPYTHON_SITE=<lib/...>]
#         -P package_checks.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

# Every component alone, from the prefix `prefix`: the components consumer configured once (a
# folder per component, each with find_package(noc COMPONENTS <c>) alone) and built, then the
# same sources compiled and linked from each noc-<c>.pc alone (`pkg-config --static` for a static
# prefix, whose plain --libs must name the same noc libraries), and all of them run. The text, noc and capi
# programs shape and render "abc" with FONT and PACK.
function(check_components prefix label)
  set(source "${SOURCE}/tests/package/components_consumer")
  set(work "${WORK}/components-${label}")
  file(MAKE_DIRECTORY "${work}/out")
  run("configuring the components consumer (${label})" ${CMAKE_COMMAND} -S "${source}"
      -B "${work}/cmake" -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}")
  include(ProcessorCount)
  ProcessorCount(jobs)
  run("building it (${label})" ${CMAKE_COMMAND} --build "${work}/cmake" -j ${jobs})
  find_program(PKG_CONFIG pkg-config REQUIRED)
  find_program(CXX NAMES c++ g++ REQUIRED)
  find_program(CC NAMES cc gcc REQUIRED)
  set(ENV{PKG_CONFIG_PATH} "${prefix}/lib/pkgconfig")
  set(static "")
  set(rpath "")
  if(label STREQUAL "static")
    set(static --static)
  else()
    set(rpath "-Wl,-rpath,${prefix}/lib") # pkg-config gives none
  endif()
  set(components base pack core font text image noc atlas capi)
  foreach(c IN LISTS components)
    if(c STREQUAL "noc")
      set(module noc)
    else()
      set(module noc-${c})
    endif()
    run("pkg-config ${static} --cflags --libs ${module} (${label})" ${PKG_CONFIG} ${static}
        --cflags --libs ${module})
    string(STRIP "${out}" flags)
    if(static)
      # Plain --libs (what a program usually asks) names the same noc libraries, in the same
      # order: --static adds only the system libraries' own private ones.
      run("pkg-config --libs ${module} (${label})" ${PKG_CONFIG} --libs ${module})
      string(REGEX MATCHALL "-lnoc[a-z_]*" plain_noc "${out}")
      string(REGEX MATCHALL "-lnoc[a-z_]*" static_noc "${flags}")
      if(NOT plain_noc STREQUAL static_noc)
        message(FATAL_ERROR "static ${module}.pc: --libs names ${plain_noc}, --static --libs "
                            "${static_noc} (a static library's consumers link all it links)")
      endif()
    endif()
    separate_arguments(flags UNIX_COMMAND "${flags}")
    if(c STREQUAL "capi")
      set(compiler ${CC} -std=c99 "${source}/use_capi.c")
    else()
      set(compiler ${CXX} -std=c++17 "-I${source}" "${source}/use_${c}.cpp")
    endif()
    run("compiling and linking use_${c} from ${module}.pc alone (${label})" ${compiler} ${flags}
        ${rpath} -o "${work}/pc_use_${c}")
    foreach(how find_package pkg-config)
      if(how STREQUAL "find_package")
        set(exe "${work}/cmake/one-${c}/use_${c}")
      else()
        set(exe "${work}/pc_use_${c}")
      endif()
      run("running ${exe}" env -u LD_LIBRARY_PATH "${exe}" "${PACK}" "${FONT}" "${work}/out")
      string(STRIP "${out}" out)
      message(STATUS "${label}, ${how}: ${out}")
    endforeach()
  endforeach()
endfunction()

if(SHARED)
  # A shared build of the libraries and `noc`, installed, run from the prefix with no help.
  # With OpenImageIO where the machine has it (libopenimageio-dev), so the optional image
  # formats are built and run somewhere.
  execute_process(COMMAND pkg-config --exists OpenImageIO RESULT_VARIABLE no_oiio)
  if(no_oiio EQUAL 0)
    set(oiio ON)
  else()
    set(oiio OFF)
  endif()
  run("configuring a shared build" ${CMAKE_COMMAND} -S "${SOURCE}" -B "${WORK}/shared"
      -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=ON -DNOC_BUILD_TESTS=OFF
      # -O1: this build checks linking, exports and the prefix, not speed, and compiles in
      # about half the time (it still inlines as the shipped build does, so the exports match).
      "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELEASE=-O1 -DNDEBUG"
      -DNOC_BUILD_BENCHES=OFF -DNOC_WITH_OPENIMAGEIO=${oiio})
  include(ProcessorCount)
  ProcessorCount(jobs)
  run("building it" ${CMAKE_COMMAND} --build "${WORK}/shared" -j ${jobs})
  set(prefix "${WORK}/shared-prefix")
  run("installing it" ${CMAKE_COMMAND} --install "${WORK}/shared" --prefix "${prefix}")
  file(GLOB libs "${prefix}/lib/libnoc_pack.so*")
  run("reading the SONAME" readelf -d "${prefix}/lib/libnoc_pack.so")
  if(NOT out MATCHES "SONAME\\) +Library soname: \\[libnoc_pack\\.so\\.0\\.1\\]")
    message(FATAL_ERROR "libnoc_pack.so has no versioned SONAME:\n${out}")
  endif()
  # Moved elsewhere, the prefix still runs: the RPATHs are relative.
  file(RENAME "${prefix}" "${WORK}/moved")
  run("the installed shared noc" env -u LD_LIBRARY_PATH "${WORK}/moved/bin/noc" --version)
  if(NOT out MATCHES "^noc [0-9]+\\.[0-9]+\\.[0-9]+")
    message(FATAL_ERROR "noc --version printed: ${out}")
  endif()
  run("the installed shared noc reading a pack" "${WORK}/moved/bin/noc" info "${PACK}")
  if(oiio)
    # A frame in the format its name says, through OpenImageIO: a TIFF, not PNG bytes.
    run("noc render -o x.tif with OpenImageIO" "${WORK}/moved/bin/noc" render "${PACK}"
        --font "${FONT}" --text "abc" -o "${WORK}/frame.tif")
    file(READ "${WORK}/frame.tif" magic LIMIT 4 HEX)
    if(NOT magic STREQUAL "49492a00")
      message(FATAL_ERROR "noc render -o frame.tif wrote bytes starting ${magic}, not a TIFF")
    endif()
    message(STATUS "shared build with OpenImageIO: noc render wrote a TIFF")
  else()
    message(STATUS "no OpenImageIO on this machine: the shared build is without it")
  endif()
  # The C API's library exports its entry points and no other function of its own.
  run("listing libnoc_capi.so's symbols" nm -D --defined-only "${WORK}/moved/lib/libnoc_capi.so")
  string(REGEX MATCHALL "[^\n]* T [^\n]*" functions "${out}")
  foreach(f IN LISTS functions)
    if(NOT f MATCHES " T noc_")
      message(FATAL_ERROR "libnoc_capi.so exports ${f}")
    endif()
  endforeach()
  if(NOT out MATCHES " T noc_bake\n" OR NOT out MATCHES " T noc_last_error\n")
    message(FATAL_ERROR "libnoc_capi.so lacks the C API:\n${out}")
  endif()
  # Hidden visibility: the libraries export noc's own symbols (and the standard library's
  # template instantiations, which libstdc++ declares visible), never the OpenCL bindings',
  # stb's or a source file's helpers.
  file(GLOB shared_libs "${WORK}/moved/lib/libnoc*.so")
  foreach(lib IN LISTS shared_libs)
    run("listing ${lib}'s symbols" nm -D --defined-only -C "${lib}")
    string(REPLACE "\n" ";" symbols "${out}")
    set(exported 0)
    foreach(line IN LISTS symbols)
      if(NOT line MATCHES "^[0-9a-f]+ [TWVDBRiu] (.*)$")
        continue()
      endif()
      set(sym "${CMAKE_MATCH_1}")
      math(EXPR exported "${exported} + 1")
      if(sym MATCHES "noc::|^noc_")
        continue()
      endif()
      if(NOT sym MATCHES "^((typeinfo|typeinfo name|vtable|VTT|guard variable) for )?([a-z0-9_ ]+[&*]? )?(std::|__gnu_cxx::)")
        message(FATAL_ERROR "${lib} exports ${sym}")
      endif()
    endforeach()
    get_filename_component(name "${lib}" NAME)
    message(STATUS "${name}: ${exported} symbols exported")
  endforeach()
  # The shared Python module loads its libraries from the moved prefix too.
  file(GLOB_RECURSE module "${WORK}/moved/lib/python*/_noc.cpython*.so")
  if(PYTHON AND NOT module)
    message(FATAL_ERROR "the shared install holds no Python module (lib/python*/.../noc/_noc*.so)")
  endif()
  if(PYTHON)
    get_filename_component(package "${module}" DIRECTORY)
    get_filename_component(site "${package}" DIRECTORY)
    run("importing the moved shared module" env -u LD_LIBRARY_PATH "PYTHONPATH=${site}" ${PYTHON}
        -c "import noc, sys\nprint(noc.__file__, noc.read_pack(sys.argv[1]).glyph_count)" "${PACK}")
    message(STATUS "shared Python module: ${out}")
  endif()
  check_components("${WORK}/moved" shared)
  message(STATUS "shared: ${libs}; the moved prefix runs")
  return()
endif()

set(prefix "${WORK}/prefix")
run("cmake --install" ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${prefix}")
foreach(f include/noc/version.hpp share/doc/noc/LICENSE lib/pkgconfig/noc.pc
          lib/pkgconfig/noc-pack.pc lib/cmake/noc/noc-pack-targets.cmake)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "the install lacks ${f}")
  endif()
endforeach()
# The pack component's files name none of the device, font or image libraries.
foreach(f noc-pack-targets.cmake noc-base-targets.cmake)
  file(READ "${prefix}/lib/cmake/noc/${f}" text)
  foreach(dep OpenCL Freetype HarfBuzz HARFBUZZ OpenEXR PNG::)
    if(text MATCHES "${dep}")
      message(FATAL_ERROR "${f} references ${dep}")
    endif()
  endforeach()
endforeach()

# OpenCL C++ types stay inside the library: no installed header includes the bindings, and no
# exported target or .pc file sets CL_HPP_* for its consumers.
file(GLOB_RECURSE installed_headers "${prefix}/include/noc/*.hpp" "${prefix}/include/noc/*.h")
foreach(h IN LISTS installed_headers)
  file(READ "${h}" text)
  if(text MATCHES "#include [<\"](CL/|noc/runtime/opencl\\.hpp|noc/runtime/runtime_cl\\.hpp)")
    message(FATAL_ERROR "the installed header ${h} includes OpenCL's C++ bindings")
  endif()
endforeach()
file(GLOB installed_configs "${prefix}/lib/cmake/noc/*.cmake" "${prefix}/lib/pkgconfig/*.pc")
foreach(f IN LISTS installed_configs)
  file(READ "${f}" text)
  if(text MATCHES "CL_HPP_|CL_TARGET_OPENCL_VERSION")
    message(FATAL_ERROR "${f} sets the OpenCL bindings' settings for consumers")
  endif()
endforeach()
run("configuring the every-header consumer" ${CMAKE_COMMAND}
    -S "${SOURCE}/tests/package/headers_consumer" -B "${WORK}/headers" -G "${GENERATOR}"
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}")
run("building it (its own CL_HPP_* settings)" ${CMAKE_COMMAND} --build "${WORK}/headers")
run("running it" "${WORK}/headers/headers_consumer")
if(NOT out MATCHES "^noc [0-9.]+, [0-9]+ devices, [0-9]+ OpenCL platforms")
  message(FATAL_ERROR "the every-header consumer printed: ${out}")
endif()

# The pack component alone, with every other dependency made unfindable.
run("configuring the pack-only consumer" ${CMAKE_COMMAND} -S "${SOURCE}/tests/package/pack_consumer"
    -B "${WORK}/pack" -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}"
    -DCMAKE_DISABLE_FIND_PACKAGE_OpenCL=ON -DCMAKE_DISABLE_FIND_PACKAGE_Freetype=ON
    -DCMAKE_DISABLE_FIND_PACKAGE_PNG=ON -DCMAKE_DISABLE_FIND_PACKAGE_OpenEXR=ON
    -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON)
run("building it" ${CMAKE_COMMAND} --build "${WORK}/pack")
run("running it" "${WORK}/pack/pack_consumer" "${PACK}")
if(NOT out MATCHES "glyphs")
  message(FATAL_ERROR "the pack-only consumer printed: ${out}")
endif()
run("ldd of the pack-only consumer" ldd "${WORK}/pack/pack_consumer")
if(out MATCHES "OpenCL|freetype|harfbuzz|png|OpenEXR")
  message(FATAL_ERROR "the pack-only consumer loads device, font or image libraries:\n${out}")
endif()
# Everything after the pack component, in one configure: the caller's variables survive.
run("configuring it with every component" ${CMAKE_COMMAND} -S "${SOURCE}/tests/package/pack_consumer"
    -B "${WORK}/all" -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}"
    -DNOC_ALL=ON)

# pkg-config: the same program compiled and linked from noc-pack.pc alone.
find_program(PKG_CONFIG pkg-config REQUIRED)
find_program(CXX NAMES c++ g++ REQUIRED)
set(ENV{PKG_CONFIG_PATH} "${prefix}/lib/pkgconfig")
run("pkg-config --cflags --libs noc-pack" ${PKG_CONFIG} --cflags --libs noc-pack)
string(STRIP "${out}" flags)
separate_arguments(flags UNIX_COMMAND "${flags}")
run("compiling with pkg-config's flags" ${CXX} -std=c++17
    "${SOURCE}/tests/package/pack_consumer/main.cpp" ${flags} -o "${WORK}/pc_consumer")
run("running it" "${WORK}/pc_consumer" "${PACK}")
run("pkg-config --libs noc" ${PKG_CONFIG} --libs noc)
if(NOT out MATCHES "-lnoc( |$)" OR NOT out MATCHES "-lOpenCL")
  message(FATAL_ERROR "pkg-config --libs noc: ${out}")
endif()

# The C API from C: find_package(noc COMPONENTS capi) in a C-only project, then pkg-config.
run("configuring the C API consumer" ${CMAKE_COMMAND} -S "${SOURCE}/tests/package/capi_consumer"
    -B "${WORK}/capi" -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}")
run("building it" ${CMAKE_COMMAND} --build "${WORK}/capi")
run("running it" "${WORK}/capi/capi_consumer" "${PACK}")
if(NOT out MATCHES "glyphs, [0-9]+ texels inferred")
  message(FATAL_ERROR "the C API consumer printed: ${out}")
endif()
find_program(CC NAMES cc gcc REQUIRED)
run("pkg-config --cflags --libs noc-capi" ${PKG_CONFIG} --cflags --libs noc-capi)
string(STRIP "${out}" flags)
separate_arguments(flags UNIX_COMMAND "${flags}")
run("compiling C with pkg-config's flags" ${CC} -std=c99
    "${SOURCE}/tests/package/capi_consumer/main.c" ${flags} -o "${WORK}/pc_capi_consumer")
run("running it" "${WORK}/pc_capi_consumer" "${PACK}")

check_components("${prefix}" static)

# The Python package, imported from the prefix's site folder, its stubs beside it.
if(PYTHON)
  if(NOT EXISTS "${prefix}/${PYTHON_SITE}")
    message(FATAL_ERROR "the install lacks the Python module's folder ${PYTHON_SITE}")
  endif()
  # (No semicolons: CMake would split the argument there.)
  run("importing noc from the prefix" env "PYTHONPATH=${prefix}/${PYTHON_SITE}" ${PYTHON} -c
      "import noc, sys\nprint(noc.__file__)\nprint(noc.__version__, noc.read_pack(sys.argv[1]).glyph_count)"
      "${PACK}")
  if(NOT out MATCHES "^${prefix}/${PYTHON_SITE}/noc/__init__\\.py\n[0-9.]+ [0-9]+")
    message(FATAL_ERROR "import noc from the prefix printed: ${out}")
  endif()
  foreach(f __main__.py _noc.pyi py.typed)
    if(NOT EXISTS "${prefix}/${PYTHON_SITE}/noc/${f}")
      message(FATAL_ERROR "the install lacks the Python package's ${f}")
    endif()
  endforeach()
endif()
message(STATUS "package checks passed")
