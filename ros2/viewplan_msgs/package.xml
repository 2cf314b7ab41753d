<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypenamespace="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>viewplan_msgs</name>
  <version>0.1.0</version>
  <description>
    The message types of viewplan (multi-camera view direction planning for a walking
    robot), for ROS 2 workspaces that read or command a viewplan run. Generated from the
    project's idl/ by tools/ros2/idl_to_msg.py; do not edit the .msg files by hand.
  </description>
  <maintainer email="viewplan@example.invalid">viewplan developers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <depend>builtin_interfaces</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
