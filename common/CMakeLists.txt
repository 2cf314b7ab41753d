# The science core: no DDS, clocks, threads or files. Eigen only.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(viewplan_core STATIC
  src/geometry.cpp
  src/walking.cpp
  src/route_follower.cpp
  src/stereo_camera.cpp
  src/camera_calibration.cpp
  src/camera_assignment.cpp
  src/ekf.cpp
  src/active_set.cpp
  src/deferred_landmarks.cpp
  src/passive_landmarks.cpp
  src/landmark_parking.cpp
  src/information.cpp
  src/block_posterior.cpp
  src/view_grid_geometry.cpp
  src/planner.cpp
  src/scenario.cpp
  src/strategy.cpp
  src/world.cpp
  src/prior_means.cpp
  src/estimator.cpp
  src/task_problems.cpp
  src/view_planner.cpp
  src/task_bids.cpp
  src/run_record.cpp
  src/simulation.cpp
  src/evaluation.cpp)
add_library(viewplan::core ALIAS viewplan_core)
target_include_directories(viewplan_core PUBLIC include)
target_link_libraries(viewplan_core PUBLIC Eigen3::Eigen)
target_compile_features(viewplan_core PUBLIC cxx_std_20)
viewplan_set_warnings(viewplan_core)

# YAML scenarios and camera calibrations: text in, structs out (reading the file is the
# caller's job).
find_package(yaml-cpp REQUIRED)
target_sources(viewplan_core PRIVATE src/scenario_yaml.cpp src/scenario_yaml_writer.cpp
  src/scenario_keys.cpp src/camera_calibration_yaml.cpp)
target_link_libraries(viewplan_core PRIVATE yaml-cpp)
