# Code generation from idl/, at build time (nothing generated is committed).
#
# viewplan_add_wire_types(IDL_ROOT <dir> FILES <relative .idl paths> [PREFIX <name>])
# defines, with <name> = viewplan_wire unless PREFIX says otherwise,
#   <name>                    INTERFACE: the plain C++ structs service code uses (no vendor);
#   <name>_vendor_generated   STATIC: the VIEWPLAN_DDS vendor's type support (idlc or
#                             fastddsgen output);
# and sets VIEWPLAN_WIRE_CONVERSIONS to the generated conversions between the two, which
# the transport library compiles. A second PREFIX makes a second, separate set of types
# (the ROS 2 listener test's, from upstream .msg files), never linked with the first.

find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(VIEWPLAN_IDLGEN "${CMAKE_CURRENT_LIST_DIR}/viewplan_idlgen.py")
set(VIEWPLAN_TYPEHASH "${CMAKE_CURRENT_LIST_DIR}/viewplan_typehash.py")  # imported by it
set(VIEWPLAN_ROSMSG "${CMAKE_CURRENT_LIST_DIR}/viewplan_rosmsg.py")  # imported by it

if(VIEWPLAN_DDS STREQUAL "cyclonedds")
  find_package(CycloneDDS 0.10 REQUIRED)
  find_program(VIEWPLAN_IDLC idlc REQUIRED)
elseif(VIEWPLAN_DDS STREQUAL "fastdds")
  find_package(fastcdr REQUIRED)
  find_package(fastrtps 2.9 REQUIRED)
  find_program(VIEWPLAN_FASTDDSGEN fastddsgen REQUIRED)
endif()  # no vendor: the plain types only (the fuzz project, tests/fuzz/)

# viewplan_add_plain_wire_types(IDL_ROOT <dir> FILES <relative .idl paths> [PREFIX <name>]
#                               [CONVERSIONS <file>])
# defines <name> (default viewplan_wire), INTERFACE: the plain C++ structs, which need no
# vendor; with CONVERSIONS, the same generator run also writes the VIEWPLAN_DDS vendor's
# conversions to <file>.
function(viewplan_add_plain_wire_types)
  cmake_parse_arguments(ARG "" "IDL_ROOT;PREFIX;CONVERSIONS" "FILES" ${ARGN})
  if(NOT ARG_PREFIX)
    set(ARG_PREFIX viewplan_wire)
  endif()
  set(gen "${CMAKE_CURRENT_BINARY_DIR}/generated/${ARG_PREFIX}")
  set(idl_paths "")
  set(plain_headers "${gen}/plain/viewplan/wire/all_types.hpp"
                    "${gen}/plain/viewplan/wire/ros_types.hpp"
                    "${gen}/plain/viewplan/wire/bounded_string.hpp")
  foreach(rel IN LISTS ARG_FILES)
    list(APPEND idl_paths "${ARG_IDL_ROOT}/${rel}")
    string(REGEX REPLACE "\\.idl$" ".hpp" header "${rel}")
    list(APPEND plain_headers "${gen}/plain/viewplan/wire/${header}")
  endforeach()
  set(vendor_out "")
  if(ARG_CONVERSIONS)
    set(vendor_out --${VIEWPLAN_DDS}-out "${ARG_CONVERSIONS}")
  endif()
  add_custom_command(
    OUTPUT ${plain_headers} ${ARG_CONVERSIONS}
    COMMAND Python3::Interpreter "${VIEWPLAN_IDLGEN}" --idl-root "${ARG_IDL_ROOT}"
            --plain-out "${gen}/plain" ${vendor_out} ${ARG_FILES}
    DEPENDS "${VIEWPLAN_IDLGEN}" "${VIEWPLAN_TYPEHASH}" "${VIEWPLAN_ROSMSG}" ${idl_paths}
    COMMENT "viewplan_idlgen: plain C++ wire types ${vendor_out}"
    VERBATIM)
  add_custom_target(${ARG_PREFIX}_headers DEPENDS ${plain_headers})
  add_library(${ARG_PREFIX} INTERFACE)
  if(ARG_PREFIX STREQUAL "viewplan_wire")
    add_library(viewplan::wire ALIAS viewplan_wire)
  endif()
  target_include_directories(${ARG_PREFIX} SYSTEM INTERFACE "${gen}/plain")
  add_dependencies(${ARG_PREFIX} ${ARG_PREFIX}_headers)
endfunction()

function(viewplan_add_wire_types)
  cmake_parse_arguments(ARG "" "IDL_ROOT;PREFIX" "FILES" ${ARGN})
  if(NOT ARG_PREFIX)
    set(ARG_PREFIX viewplan_wire)
  endif()
  set(gen "${CMAKE_CURRENT_BINARY_DIR}/generated/${ARG_PREFIX}")
  set(idl_paths "")
  foreach(rel IN LISTS ARG_FILES)
    list(APPEND idl_paths "${ARG_IDL_ROOT}/${rel}")
  endforeach()

  # ---- plain structs and this vendor's conversions (one generator run for all files)
  set(conversions "${gen}/${VIEWPLAN_DDS}_conversions.cpp")
  viewplan_add_plain_wire_types(IDL_ROOT "${ARG_IDL_ROOT}" PREFIX ${ARG_PREFIX}
                                CONVERSIONS "${conversions}" FILES ${ARG_FILES})

  # ---- the vendor's own type support
  set(vendor_sources "")
  if(VIEWPLAN_DDS STREQUAL "cyclonedds")
    foreach(rel IN LISTS ARG_FILES)
      get_filename_component(dir "${rel}" DIRECTORY)
      get_filename_component(name "${rel}" NAME_WE)
      set(out "${gen}/cyclonedds/${dir}")
      add_custom_command(
        OUTPUT "${out}/${name}.c" "${out}/${name}.h"
        COMMAND ${CMAKE_COMMAND} -E make_directory "${out}"
        COMMAND "${VIEWPLAN_IDLC}" -I "${ARG_IDL_ROOT}" -o "${out}" "${ARG_IDL_ROOT}/${rel}"
        DEPENDS ${idl_paths}
        COMMENT "idlc ${rel}"
        VERBATIM)
      list(APPEND vendor_sources "${out}/${name}.c")  # C, not C++ (it uses _Alignof)
    endforeach()
    set(vendor_include "${gen}/cyclonedds")
    set(vendor_libraries CycloneDDS::ddsc)
  else()
    # fastddsgen writes into one flat folder, so it runs once per IDL folder.
    set(dirs "")
    foreach(rel IN LISTS ARG_FILES)
      get_filename_component(dir "${rel}" DIRECTORY)
      list(APPEND dirs "${dir}")
      list(APPEND files_in_${dir} "${rel}")
    endforeach()
    list(REMOVE_DUPLICATES dirs)
    foreach(dir IN LISTS dirs)
      set(out "${gen}/fastdds/${dir}")
      set(outputs "")
      set(inputs "")
      foreach(rel IN LISTS files_in_${dir})
        get_filename_component(name "${rel}" NAME_WE)
        list(APPEND outputs "${out}/${name}.cxx" "${out}/${name}PubSubTypes.cxx")
        list(APPEND inputs "${ARG_IDL_ROOT}/${rel}")
      endforeach()
      # Its own temporary folder (-t): fastddsgen preprocesses each IDL into
      # <temp>/<file name>.cc (strace: /tmp/Header.idl.cc by default), so two runs at once
      # that both read, say, Header.idl (the project's types and the tests' ROS 2
      # reference types) overwrite each other's copy, and one parses an empty file
      # ("Header.idl:1:0: error: mismatched input '<EOF>'", seen in a -j2 build).
      add_custom_command(
        OUTPUT ${outputs}
        COMMAND ${CMAKE_COMMAND} -E make_directory "${out}" "${out}.tmp"
        COMMAND "${VIEWPLAN_FASTDDSGEN}" -I "${ARG_IDL_ROOT}" -d "${out}" -t "${out}.tmp" -replace
                ${inputs}
        DEPENDS ${idl_paths}
        COMMENT "fastddsgen ${dir}"
        VERBATIM)
      list(APPEND vendor_sources ${outputs})
    endforeach()
    set(vendor_include "${gen}/fastdds")
    set(vendor_libraries fastrtps fastcdr)
  endif()

  add_library(${ARG_PREFIX}_vendor_generated STATIC ${vendor_sources})
  set_target_properties(${ARG_PREFIX}_vendor_generated PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${ARG_PREFIX}_vendor_generated PRIVATE -w)  # not our code
  target_include_directories(${ARG_PREFIX}_vendor_generated SYSTEM PUBLIC "${vendor_include}")
  target_link_libraries(${ARG_PREFIX}_vendor_generated PUBLIC ${vendor_libraries})

  set(VIEWPLAN_WIRE_CONVERSIONS "${conversions}" PARENT_SCOPE)
endfunction()
