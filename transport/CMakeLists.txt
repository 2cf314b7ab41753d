# The transport layer: one API (include/viewplan/transport/transport.hpp), the in-memory
# backend, and the backend of the DDS vendor chosen by VIEWPLAN_DDS. Only the files under
# src/cyclonedds/ and src/fastdds/ (and what is generated for them) see a vendor header.

file(GLOB_RECURSE idl_files RELATIVE "${PROJECT_SOURCE_DIR}/idl" CONFIGURE_DEPENDS
     "${PROJECT_SOURCE_DIR}/idl/*.idl")
list(SORT idl_files)
viewplan_add_wire_types(IDL_ROOT "${PROJECT_SOURCE_DIR}/idl" FILES ${idl_files})

viewplan_add_transport(viewplan_transport WIRE viewplan_wire)
add_library(viewplan::transport ALIAS viewplan_transport)
