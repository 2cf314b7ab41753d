# Where one camera is to look at an instant (topics viewplan/camera/<name>/command).
# Generated from idl/viewplan_msgs/msg/ViewCommand.idl by tools/ros2/idl_to_msg.py.

uint8 TASK_SL=0
uint8 TASK_OT=1

std_msgs/Header header
MessageInfo info
string camera
uint32 instant
float64 pan
float64 tilt
uint8 task
bool has_target
uint32 target_id
uint32 filter_updates
float64 information_before
float64 predicted_gain
float64 planning_time
uint32 late_tasks
