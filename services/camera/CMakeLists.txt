viewplan_add_service(camera)
# The image model (scenario cameras.<name>.model: image) renders and detects with OpenCV.
target_link_libraries(viewplan_camera_service PUBLIC viewplan::imaging)
