# Simulated truth at one instant (topic viewplan/world/truth). Simulation only.
# Generated from idl/viewplan_msgs/msg/GroundTruth.idl by tools/ros2/idl_to_msg.py.

std_msgs/Header header
MessageInfo info
uint32 instant
uint8 support_foot
geometry_msgs/Pose support_foot_pose
float64 support_foot_heading
geometry_msgs/Pose head_pose
FeatureState[] features
