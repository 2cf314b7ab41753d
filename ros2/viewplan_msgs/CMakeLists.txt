# The ROS 2 interface package of viewplan's own types. Build it in a ROS 2 workspace
# (copy or link this folder into <ws>/src, then `colcon build --packages-select
# viewplan_msgs`); it is not part of viewplan's own CMake build.
cmake_minimum_required(VERSION 3.8)
project(viewplan_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)

file(GLOB msg_files RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "msg/*.msg")
rosidl_generate_interfaces(${PROJECT_NAME}
  ${msg_files}
  DEPENDENCIES builtin_interfaces std_msgs geometry_msgs)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
