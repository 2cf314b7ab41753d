viewplan_add_service(camera)
# The image model (scenario cameras.<name>.model: image) renders and detects with OpenCV.
target_link_libraries(viewplan_camera_service PUBLIC viewplan::imaging)
# Its images for ROS 2 and the debug dump: PNG with libpng (png_encoding.hpp says why not
# OpenCV's imgcodecs).
find_package(PNG REQUIRED)
target_sources(viewplan_camera_service PRIVATE camera_images.cpp png_encoding.cpp)
target_link_libraries(viewplan_camera_service PUBLIC PNG::PNG)
# Images from a recorded PNG sequence (libpng), or from stereo video files and devices with
# OpenCV's videoio: not in the container image, where videoio brings 179 more Debian
# packages (docker/Dockerfile sets VIEWPLAN_VIDEOIO=OFF; video_capture_source.hpp).
target_sources(viewplan_camera_service PRIVATE image_source.cpp)
if(VIEWPLAN_VIDEOIO)
  include(ViewplanOpenCV)
  viewplan_find_opencv(videoio)
  target_sources(viewplan_camera_service PRIVATE video_capture_source.cpp)
  target_link_libraries(viewplan_camera_service PUBLIC viewplan::opencv_videoio)
else()
  target_sources(viewplan_camera_service PRIVATE video_capture_source_disabled.cpp)
endif()
