# Run control, from the run supervisor to every service (topic viewplan/run/control).
# Generated from idl/viewplan_msgs/msg/RunControl.idl by tools/ros2/idl_to_msg.py.

uint8 START=1
uint8 STOP=2
uint8 ABORT=3

std_msgs/Header header
MessageInfo info
uint8 command
string run_name
string scenario
string strategy
uint64 seed
string reason
