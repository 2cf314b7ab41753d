# True state of one landmark or object (part of GroundTruth).
# Generated from idl/viewplan_msgs/msg/FeatureState.idl by tools/ros2/idl_to_msg.py.

uint8 KIND_LANDMARK=0
uint8 KIND_OBJECT=1

uint32 id
uint8 kind
geometry_msgs/Point position
geometry_msgs/Vector3 velocity
