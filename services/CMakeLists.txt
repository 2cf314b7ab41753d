find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

# The service classes: science core + transport, no vendor.
add_library(viewplan_services STATIC
  common/src/run_settings.cpp
  common/src/topics.cpp
  common/src/wire_convert.cpp
  common/src/checkpoint.cpp
  common/src/sample_checks.cpp
  common/src/service.cpp
  common/src/service_main.cpp
  common/src/world_service.cpp
  common/src/camera_service.cpp
  common/src/estimator_service.cpp
  common/src/planner_service.cpp
  common/src/recorder_service.cpp
  common/src/results.cpp
  common/src/ros_outputs.cpp
  common/src/supervisor.cpp
  common/src/timing_log.cpp)
add_library(viewplan::services ALIAS viewplan_services)
target_include_directories(viewplan_services PUBLIC common/include)
# Default scenario files are found in the source tree, whatever the working directory.
target_compile_definitions(viewplan_services PUBLIC VIEWPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(viewplan_services
  PUBLIC viewplan::core viewplan::transport CLI11::CLI11
  PRIVATE nlohmann_json::nlohmann_json)
viewplan_set_warnings(viewplan_services)

# Every executable of a run lands in one folder, where `viewplan run` finds its siblings.
set(VIEWPLAN_BIN_DIR ${CMAKE_BINARY_DIR}/bin CACHE INTERNAL "")
foreach(service world camera estimator planner recorder)
  add_executable(viewplan_${service} ${service}/main.cpp)
  target_link_libraries(viewplan_${service} PRIVATE viewplan::services)
  set_target_properties(viewplan_${service} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${VIEWPLAN_BIN_DIR})
  viewplan_set_warnings(viewplan_${service})
endforeach()

# What `viewplan sweep` runs (pure, unit-tested: tests/services/sweep_test.cpp).
add_library(viewplan_sweep_plan STATIC viewplan/sweep_plan.cpp)
add_library(viewplan::sweep_plan ALIAS viewplan_sweep_plan)
target_include_directories(viewplan_sweep_plan PUBLIC viewplan)
target_link_libraries(viewplan_sweep_plan PUBLIC viewplan::core)
viewplan_set_warnings(viewplan_sweep_plan)

add_executable(viewplan viewplan/main.cpp viewplan/process.cpp viewplan/bench_latency.cpp
                        viewplan/sweep.cpp viewplan/bin_dirs.cpp)
target_link_libraries(viewplan PRIVATE viewplan::services viewplan::sweep_plan
                                       nlohmann_json::nlohmann_json)
set_target_properties(viewplan PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${VIEWPLAN_BIN_DIR})
viewplan_set_warnings(viewplan)
# The raw-DDS baseline of `viewplan bench latency`.
add_executable(viewplan_latency_probe latency_probe/main.cpp)
target_link_libraries(viewplan_latency_probe PRIVATE viewplan::services)
set_target_properties(viewplan_latency_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${VIEWPLAN_BIN_DIR})
viewplan_set_warnings(viewplan_latency_probe)
add_dependencies(viewplan viewplan_latency_probe)
# The figures script, beside the executables, where `viewplan` looks for it.
configure_file(${PROJECT_SOURCE_DIR}/tools/report/viewplan_figures.py
               ${VIEWPLAN_BIN_DIR}/viewplan_figures.py COPYONLY)
configure_file(${PROJECT_SOURCE_DIR}/tools/report/viewplan_sweep_figures.py
               ${VIEWPLAN_BIN_DIR}/viewplan_sweep_figures.py COPYONLY)

add_subdirectory(transport_demo)
