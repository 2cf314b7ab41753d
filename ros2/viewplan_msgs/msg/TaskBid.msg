# What one task's planner offers the cameras for an instant, under strategy S4 (topic
# viewplan/plan/bids): the direction it would point each camera, and the task's relative
# gain (v - v')/v from every subset of cameras, each at its direction. The assignment
# process decides from the bids alone which task each camera serves (core/task_bids.hpp).
# Generated from idl/viewplan_msgs/msg/TaskBid.idl by tools/ros2/idl_to_msg.py.

std_msgs/Header header
MessageInfo info
uint32 instant
uint8 task
bool has_object
uint32 object_id
float64 weight
float64 distance
float64 information_before
string[] cameras
float64[] pan
float64[] tilt
float64[] relative_gains
uint32 filter_updates
float64 planning_time
