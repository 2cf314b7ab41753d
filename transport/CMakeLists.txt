# The transport layer: one API (include/viewplan/transport/transport.hpp), the in-memory
# backend, and the backend of the DDS vendor chosen by VIEWPLAN_DDS. Only the files under
# src/cyclonedds/ and src/fastdds/ (and what is generated for them) see a vendor header.

file(GLOB_RECURSE idl_files RELATIVE "${PROJECT_SOURCE_DIR}/idl" CONFIGURE_DEPENDS
     "${PROJECT_SOURCE_DIR}/idl/*.idl")
list(SORT idl_files)
viewplan_add_wire_types(IDL_ROOT "${PROJECT_SOURCE_DIR}/idl" FILES ${idl_files})

add_library(viewplan_transport STATIC
  src/transport.cpp
  src/inproc/inproc_participant.cpp
  src/${VIEWPLAN_DDS}/${VIEWPLAN_DDS}_participant.cpp
  ${VIEWPLAN_WIRE_CONVERSIONS})
add_library(viewplan::transport ALIAS viewplan_transport)
target_include_directories(viewplan_transport
  PUBLIC include
  PRIVATE src)
target_link_libraries(viewplan_transport
  PUBLIC viewplan::wire
  PRIVATE viewplan_wire_vendor_generated)
target_compile_features(viewplan_transport PUBLIC cxx_std_20)
viewplan_set_warnings(viewplan_transport)
