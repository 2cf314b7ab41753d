viewplan_add_service(camera)
# The image model (scenario cameras.<name>.model: image) renders and detects with OpenCV.
target_link_libraries(viewplan_camera_service PUBLIC viewplan::imaging)
# Its images for ROS 2 and the debug dump: PNG with libpng (png_encoding.hpp says why not
# OpenCV's imgcodecs).
find_package(PNG REQUIRED)
target_sources(viewplan_camera_service PRIVATE camera_images.cpp png_encoding.cpp)
target_link_libraries(viewplan_camera_service PUBLIC PNG::PNG)
