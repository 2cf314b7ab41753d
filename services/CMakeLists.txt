viewplan_glue_optimization()  # cmake/ViewplanGlueOptimization.cmake
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

# What every service shares (docs/architecture.md): the run loop, run settings, topics,
# sample checks, wire conversion, ROS outputs, timing log, result files, the registry.
add_library(viewplan_runtime STATIC
  runtime/src/run_settings.cpp
  runtime/src/topics.cpp
  runtime/src/wire_convert.cpp
  runtime/src/sample_checks.cpp
  runtime/src/service.cpp
  runtime/src/service_main.cpp
  runtime/src/run_faults.cpp
  runtime/src/service_registry.cpp
  runtime/src/setting_options.cpp
  runtime/src/results.cpp
  runtime/src/stage_times.cpp
  runtime/src/ros_outputs.cpp
  runtime/src/timing_log.cpp)
add_library(viewplan::runtime ALIAS viewplan_runtime)
target_include_directories(viewplan_runtime PUBLIC runtime/include)
# Default scenario files are found in the source tree, whatever the working directory.
target_compile_definitions(viewplan_runtime PUBLIC VIEWPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(viewplan_runtime
  PUBLIC viewplan::core viewplan::transport viewplan::ros_graph CLI11::CLI11
  PRIVATE nlohmann_json::nlohmann_json)
viewplan_set_warnings(viewplan_runtime)

# Every executable of a run lands in one folder, where `viewplan run` finds its siblings.
set(VIEWPLAN_BIN_DIR ${CMAKE_BINARY_DIR}/bin CACHE INTERNAL "")

# One service of a run, from its folder services/<name>/: the class
# (<name>_service.{hpp,cpp}, an OBJECT library so that its registration is linked in, see
# service_registry.hpp) and its executable viewplan_<name> (main.cpp).
function(viewplan_add_service name)
  add_library(viewplan_${name}_service OBJECT ${name}_service.cpp)
  target_include_directories(viewplan_${name}_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(viewplan_${name}_service PUBLIC viewplan::runtime)
  viewplan_set_warnings(viewplan_${name}_service)
  add_executable(viewplan_${name} main.cpp)
  target_link_libraries(viewplan_${name} PRIVATE viewplan_${name}_service)
  set_target_properties(viewplan_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${VIEWPLAN_BIN_DIR})
  viewplan_set_warnings(viewplan_${name})
endfunction()

# The services are the folders here with a main.cpp (runtime/ is the layer under them):
# a new service is a new folder, and nothing outside it names it.
file(GLOB service_mains RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*/main.cpp")
set(VIEWPLAN_SERVICES "")
foreach(main IN LISTS service_mains)
  get_filename_component(service "${main}" DIRECTORY)
  list(APPEND VIEWPLAN_SERVICES ${service})
endforeach()
set(VIEWPLAN_SERVICE_LIBRARIES "")
foreach(service IN LISTS VIEWPLAN_SERVICES)
  add_subdirectory(${service})
  list(APPEND VIEWPLAN_SERVICE_LIBRARIES viewplan_${service}_service)
endforeach()
# For targets that run every service in one process (`viewplan`, the unit tests): each
# must link these itself, since an OBJECT library's objects reach direct consumers only.
set(VIEWPLAN_SERVICE_LIBRARIES ${VIEWPLAN_SERVICE_LIBRARIES} CACHE INTERNAL "")
# The service kinds, for the CLI (cli/: `viewplan` builds them all).
set(VIEWPLAN_SERVICES ${VIEWPLAN_SERVICES} CACHE INTERNAL "")

