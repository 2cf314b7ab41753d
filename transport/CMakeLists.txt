# The transport layer: one API (include/viewplan/transport/transport.hpp), the in-memory
# backend, and the backend of the DDS vendor chosen by VIEWPLAN_DDS. Only the files under
# src/cyclonedds/ and src/fastdds/ (and what is generated for them) see a vendor header.

file(GLOB_RECURSE idl_files RELATIVE "${PROJECT_SOURCE_DIR}/idl" CONFIGURE_DEPENDS
     "${PROJECT_SOURCE_DIR}/idl/*.idl")
list(SORT idl_files)
viewplan_add_wire_types(IDL_ROOT "${PROJECT_SOURCE_DIR}/idl" FILES ${idl_files})

viewplan_add_transport(viewplan_transport WIRE viewplan_wire)
add_library(viewplan::transport ALIAS viewplan_transport)

# A participant as a ROS 2 node (ros_graph.hpp): on the project's own wire types, which
# have rmw_dds_common's; the tests' second transport (tests/) does without it.
add_library(viewplan_ros_graph STATIC src/ros_graph.cpp)
target_link_libraries(viewplan_ros_graph PUBLIC viewplan_transport)
viewplan_set_warnings(viewplan_ros_graph)
add_library(viewplan::ros_graph ALIAS viewplan_ros_graph)
