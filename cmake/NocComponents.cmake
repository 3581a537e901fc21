# Each component's dependencies, read from its target's real link graph at configure time: the
# one source for nocConfig.cmake's needs_<c> / externals_<c> and the .pc files' Requires and
# Requires.private (cmake/NocPkgConfig.cmake). A component that links something this file does
# not map stops the configure, so the installed package cannot drift from the targets.
#   NOC_COMPONENTS, NOC_TARGET_<c> in; for each c out:
#   NOC_NEEDS_<c>            components it needs loaded first (public and private: a static
#                            target's private ones are in its exported interface as LINK_ONLY,
#                            and a shared one's are its IMPORTED_LINK_DEPENDENT_LIBRARIES)
#   NOC_EXTERNALS_<c>        external packages a consumer's CMake must find (static: all it links;
#                            shared: the public ones)
#   NOC_PC_REQUIRES_<c>, NOC_PC_REQUIRES_PRIVATE_<c>  pkg-config module names
#   NOC_CONFIG_DEPENDENCIES  the set() lines nocConfig.cmake.in receives
# The external link items: the imported target, the key nocConfig.cmake finds it by (its
# find_dependency / pkg_check_modules call), and its pkg-config module.
set(NOC_EXTERNAL_ITEMS
  "ZLIB::ZLIB|ZLIB|zlib"
  "OpenCL::OpenCL|OpenCL|OpenCL"
  "Freetype::Freetype|Freetype|freetype2"
  "PkgConfig::NOC_HARFBUZZ|HarfBuzz|harfbuzz"
  "OpenSSL::Crypto|OpenSSL|libcrypto"
  "PNG::PNG|PNG|libpng"
  "OpenEXR::OpenEXR|OpenEXR|OpenEXR"
  "PkgConfig::NOC_OIIO|OpenImageIO|OpenImageIO")
# Plain libraries a static noc::capi names for C programs (the C++ runtime); noc-base.pc's Libs
# carry them for pkg-config.
set(NOC_RAW_LINK_ITEMS stdc++ m)

foreach(c IN LISTS NOC_COMPONENTS)
  set(NOC_COMPONENT_OF_${NOC_TARGET_${c}} ${c})
endforeach()
foreach(item IN LISTS NOC_EXTERNAL_ITEMS)
  string(REPLACE "|" ";" fields "${item}")
  list(GET fields 0 target)
  list(GET fields 1 key)
  list(GET fields 2 module)
  string(MAKE_C_IDENTIFIER "${target}" id) # ${} cannot name a variable with "::"
  set(NOC_EXTERNAL_KEY_${id} ${key})
  set(NOC_EXTERNAL_PC_${id} ${module})
endforeach()

# Appends the dependency `item` of component `c` (public or not) to the lists above.
macro(_noc_add_dependency c item public)
  string(MAKE_C_IDENTIFIER "${item}" id)
  if(DEFINED NOC_COMPONENT_OF_${item})
    set(kind component)
    set(key ${NOC_COMPONENT_OF_${item}})
    if(key STREQUAL "noc")
      set(module noc)
    else()
      set(module noc-${key})
    endif()
  elseif(DEFINED NOC_EXTERNAL_KEY_${id})
    set(kind external)
    set(key ${NOC_EXTERNAL_KEY_${id}})
    set(module ${NOC_EXTERNAL_PC_${id}})
  elseif(item IN_LIST NOC_RAW_LINK_ITEMS)
    set(kind raw)
  else()
    message(FATAL_ERROR "noc::${c} (${NOC_TARGET_${c}}) links ${item}, which "
                        "cmake/NocComponents.cmake maps to no component or external package: "
                        "add it to NOC_EXTERNAL_ITEMS and to nocConfig.cmake.in's finds")
  endif()
  if(kind STREQUAL "component")
    list(APPEND NOC_NEEDS_${c} ${key})
  elseif(kind STREQUAL "external" AND (${public} OR NOT BUILD_SHARED_LIBS))
    list(APPEND NOC_EXTERNALS_${c} ${key})
  endif()
  if(NOT kind STREQUAL "raw")
    # A static library's consumers link everything it links, with or without --static.
    if(${public} OR NOT BUILD_SHARED_LIBS)
      list(APPEND NOC_PC_REQUIRES_${c} ${module})
    else()
      list(APPEND NOC_PC_REQUIRES_PRIVATE_${c} ${module})
    endif()
  endif()
endmacro()

set(NOC_CONFIG_DEPENDENCIES "")
foreach(c IN LISTS NOC_COMPONENTS)
  set(NOC_NEEDS_${c} "")
  set(NOC_EXTERNALS_${c} "")
  set(NOC_PC_REQUIRES_${c} "")
  set(NOC_PC_REQUIRES_PRIVATE_${c} "")
  get_target_property(linked ${NOC_TARGET_${c}} LINK_LIBRARIES)
  get_target_property(interface ${NOC_TARGET_${c}} INTERFACE_LINK_LIBRARIES)
  set(public_items "")
  foreach(item IN LISTS interface)
    if(item AND NOT item MATCHES "^\\$<LINK_ONLY:")
      if(item MATCHES "^\\$<")
        message(FATAL_ERROR "noc::${c} links ${item}: cmake/NocComponents.cmake reads no "
                            "generator expressions but $<LINK_ONLY:...>")
      endif()
      list(APPEND public_items ${item})
    endif()
  endforeach()
  set(all_items "")
  foreach(item IN LISTS linked interface)
    if(item MATCHES "^\\$<LINK_ONLY:(.*)>$")
      set(item "${CMAKE_MATCH_1}")
    endif()
    if(item AND NOT item IN_LIST all_items)
      list(APPEND all_items ${item})
    endif()
  endforeach()
  foreach(item IN LISTS all_items)
    if(item IN_LIST public_items)
      _noc_add_dependency(${c} ${item} TRUE)
    else()
      _noc_add_dependency(${c} ${item} FALSE)
    endif()
  endforeach()
  foreach(v NEEDS EXTERNALS PC_REQUIRES PC_REQUIRES_PRIVATE)
    list(REMOVE_DUPLICATES NOC_${v}_${c})
  endforeach()
  list(JOIN NOC_NEEDS_${c} " " needs)
  list(JOIN NOC_EXTERNALS_${c} " " externals)
  string(APPEND NOC_CONFIG_DEPENDENCIES
    "  set(needs_${c} ${needs})\n  set(externals_${c} ${externals})\n")
endforeach()
string(STRIP "${NOC_CONFIG_DEPENDENCIES}" NOC_CONFIG_DEPENDENCIES)
list(JOIN NOC_COMPONENTS " " NOC_COMPONENTS_LIST)
