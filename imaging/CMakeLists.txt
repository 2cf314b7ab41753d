# Cameras that see pixels (issue 17): lens distortion, tag rendering, AprilTag detection and
# stereo triangulation, with OpenCV 4.6 (core, imgproc, calib3d) and libapriltag 3.3, both
# Debian 12's. No DDS: the camera service calls it, the unit tests and benchmarks too.
include(ViewplanOpenCV)
viewplan_find_opencv(core imgproc calib3d)
find_package(apriltag REQUIRED)

add_library(viewplan_imaging STATIC
  src/lens.cpp
  src/rectification.cpp
  src/pattern_drawing.cpp
  src/calibration.cpp
  src/marker_renderer.cpp
  src/tag_detector.cpp
  src/stereo_triangulation.cpp
  src/image_camera.cpp
  src/observer.cpp)
add_library(viewplan::imaging ALIAS viewplan_imaging)
target_include_directories(viewplan_imaging PUBLIC include)
target_link_libraries(viewplan_imaging
  PUBLIC viewplan::core viewplan::opencv_core viewplan::opencv_imgproc viewplan::opencv_calib3d
  PRIVATE apriltag::apriltag apriltag::apriltag-utils)  # image_u8_destroy is in -utils
viewplan_set_warnings(viewplan_imaging)
