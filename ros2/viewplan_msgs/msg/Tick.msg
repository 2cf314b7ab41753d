# One measurement instant, published by the world (topic viewplan/world/tick).
# header.stamp is the simulation time of the instant.
# Generated from idl/viewplan_msgs/msg/Tick.idl by tools/ros2/idl_to_msg.py.

uint8 LEFT_FOOT=0
uint8 RIGHT_FOOT=1

std_msgs/Header header
MessageInfo info
uint32 instant
uint32 step
uint8 phase
bool foot_change
uint8 support_foot
float64[3] control
bool last_instant
float64[3] next_control
