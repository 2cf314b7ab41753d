# Estimated landmark or object inside an Estimate.
# Generated from idl/viewplan_msgs/msg/FeatureEstimate.idl by tools/ros2/idl_to_msg.py.

uint32 id
uint8 kind
geometry_msgs/Point position
geometry_msgs/Vector3 velocity
uint32 state_offset
uint8 state_dimension
bool still
