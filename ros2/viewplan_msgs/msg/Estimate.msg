# A filter's estimate at an instant (topics viewplan/estimate/<filter>).
# The state is the support foot pose (x, y, theta) in the world followed by the features'
# states; `covariance` is its joint covariance, which is what a planner needs to predict
# the effect of a measurement: the upper triangle, row by row (the filter keeps it exactly
# symmetric), half the bytes of the whole matrix.
# Generated from idl/viewplan_msgs/msg/Estimate.idl by tools/ros2/idl_to_msg.py.

uint8 FILTER_COUPLED=0
uint8 FILTER_LOCALIZATION=1
uint8 FILTER_TRACKER=2

std_msgs/Header header
MessageInfo info
uint32 instant
bool prior
uint8 filter
uint8 support_foot
float64[3] robot
FeatureEstimate[] features
uint32 dimension
float64[] covariance
float64[9] robot_covariance
float64 compute_time
uint32 cameras_measured
uint32 predicted_through
float64[3] next_control
