# Transport bookkeeping carried by every viewplan_msgs topic, after the ROS header.
# The transport's Writer fills `sequence_number` and `send_stamp` when the sample is written.
# Generated from idl/viewplan_msgs/msg/MessageInfo.idl by tools/ros2/idl_to_msg.py.

uint64 sequence_number
builtin_interfaces/Time send_stamp
string source
