# OpenCV's modules as imported targets viewplan::opencv_<module>, from Debian's per-module
# packages (libopencv-<module>-dev). Debian ships OpenCVConfig.cmake only in libopencv-dev,
# which brings every module (43 more packages on a machine that has these three), so the
# headers and libraries are found directly.
# viewplan_find_opencv(<module>...): fails naming the package when one is missing.
function(viewplan_find_opencv)
  find_path(VIEWPLAN_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
  if(NOT VIEWPLAN_OPENCV_INCLUDE_DIR)
    message(FATAL_ERROR "OpenCV's headers are missing: install libopencv-core-dev "
                        "(scripts/install-deps.sh does)")
  endif()
  foreach(module IN LISTS ARGN)
    if(TARGET viewplan::opencv_${module})
      continue()
    endif()
    find_library(VIEWPLAN_OPENCV_${module}_LIBRARY opencv_${module})
    if(NOT VIEWPLAN_OPENCV_${module}_LIBRARY OR
       NOT EXISTS "${VIEWPLAN_OPENCV_INCLUDE_DIR}/opencv2/${module}.hpp")
      message(FATAL_ERROR "OpenCV's ${module} module is missing: install libopencv-${module}-dev "
                          "(scripts/install-deps.sh does)")
    endif()
    add_library(viewplan::opencv_${module} UNKNOWN IMPORTED GLOBAL)
    set_target_properties(viewplan::opencv_${module} PROPERTIES
      IMPORTED_LOCATION "${VIEWPLAN_OPENCV_${module}_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${VIEWPLAN_OPENCV_INCLUDE_DIR}")
  endforeach()
endfunction()
