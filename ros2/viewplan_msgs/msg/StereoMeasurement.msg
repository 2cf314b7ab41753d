# What one stereo camera measured at an instant (topics viewplan/camera/<name>/measurement).
# Generated from idl/viewplan_msgs/msg/StereoMeasurement.idl by tools/ros2/idl_to_msg.py.

std_msgs/Header header
MessageInfo info
string camera
uint32 instant
float64 pan
float64 tilt
uint32 command_instant
bool external_command
float64 compute_time
FeatureObservation[] observations
