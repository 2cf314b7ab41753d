# What a service says about itself (topic viewplan/run/status), for supervision.
# Generated from idl/viewplan_msgs/msg/ServiceStatus.idl by tools/ros2/idl_to_msg.py.

uint8 STARTING=0
uint8 READY=1
uint8 RUNNING=2
uint8 DONE=3
uint8 FAILED=4

std_msgs/Header header
MessageInfo info
string service
uint8 state
uint32 last_instant
uint64 rejected_samples
uint64 deadline_misses
string message
