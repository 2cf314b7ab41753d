# viewplan_add_transport(<target> WIRE <prefix>)
#
# The transport library (transport/include/viewplan/transport/transport.hpp, the in-memory
# backend and the backend of VIEWPLAN_DDS) built around the wire types that
# viewplan_add_wire_types(PREFIX <prefix> ...) made in the calling folder: the project's
# own (transport/), or the tests' ROS 2 reference types (tests/). One list of sources.
function(viewplan_add_transport target)
  cmake_parse_arguments(ARG "" "WIRE" "" ${ARGN})
  set(src "${PROJECT_SOURCE_DIR}/transport/src")
  add_library(${target} STATIC
    ${src}/transport.cpp
    ${src}/faults.cpp
    ${src}/ros_user_data.cpp
    ${src}/ros_discovery.cpp
    ${src}/inproc/inproc_participant.cpp
    ${src}/${VIEWPLAN_DDS}/${VIEWPLAN_DDS}_participant.cpp
    ${VIEWPLAN_WIRE_CONVERSIONS})
  target_include_directories(${target}
    PUBLIC "${PROJECT_SOURCE_DIR}/transport/include"
    PRIVATE "${src}")
  target_link_libraries(${target} PUBLIC ${ARG_WIRE} PRIVATE ${ARG_WIRE}_vendor_generated)
  target_compile_features(${target} PUBLIC cxx_std_20)
  viewplan_set_warnings(${target})
endfunction()
