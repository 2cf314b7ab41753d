viewplan_add_service(camera)
# The image model (scenario cameras.<name>.model: image) renders and detects with OpenCV.
target_link_libraries(viewplan_camera_service PUBLIC viewplan::imaging)
# Its images for ROS 2 and the debug dump: PNG with libpng (png_encoding.hpp says why not
# OpenCV's imgcodecs).
find_package(PNG REQUIRED)
target_sources(viewplan_camera_service PRIVATE camera_images.cpp png_encoding.cpp)
target_link_libraries(viewplan_camera_service PUBLIC PNG::PNG)
# Images from a recorded PNG sequence (libpng), or from stereo video files and devices with
# OpenCV's videoio, in a module the camera loads only when asked for one
# (video_capture_source.hpp says why); not in the container image, where videoio brings
# 179 more Debian packages (docker/Dockerfile sets VIEWPLAN_VIDEOIO=OFF).
target_sources(viewplan_camera_service PRIVATE image_source.cpp video_capture_loader.cpp)
target_link_libraries(viewplan_camera_service PUBLIC ${CMAKE_DL_LIBS})
if(VIEWPLAN_VIDEOIO)
  include(ViewplanOpenCV)
  viewplan_find_opencv(videoio)
  add_library(viewplan_video_capture MODULE video_capture_module.cpp)
  target_link_libraries(viewplan_video_capture PRIVATE viewplan::opencv_videoio
                        viewplan::opencv_imgproc viewplan::opencv_core)
  set_target_properties(viewplan_video_capture PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${VIEWPLAN_BIN_DIR} PREFIX "lib")
  viewplan_set_warnings(viewplan_video_capture)
  add_dependencies(viewplan_camera viewplan_video_capture)
endif()
