# One feature seen by a stereo camera (part of StereoMeasurement).
# Generated from idl/viewplan_msgs/msg/FeatureObservation.idl by tools/ros2/idl_to_msg.py.

uint32 feature_id
uint8 kind
float64[2] left_pixel
float64[2] right_pixel
float64 pixel_sigma
geometry_msgs/Point position_camera
float64[9] position_covariance
