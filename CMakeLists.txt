cmake_minimum_required(VERSION 3.25)
project(viewplan VERSION 0.1.0 DESCRIPTION "Multi-camera view direction planning over DDS"
        LANGUAGES C CXX)

# ---------------------------------------------------------------- options
set(VIEWPLAN_DDS_VENDORS cyclonedds fastdds)
set(VIEWPLAN_DDS "cyclonedds" CACHE STRING "DDS vendor to build against: cyclonedds or fastdds")
set_property(CACHE VIEWPLAN_DDS PROPERTY STRINGS ${VIEWPLAN_DDS_VENDORS})
if(NOT VIEWPLAN_DDS IN_LIST VIEWPLAN_DDS_VENDORS)
  list(JOIN VIEWPLAN_DDS_VENDORS ", " _valid_vendors)
  message(FATAL_ERROR
    "VIEWPLAN_DDS='${VIEWPLAN_DDS}' is not a DDS vendor viewplan supports. "
    "Valid values: ${_valid_vendors}. Example: cmake -DVIEWPLAN_DDS=fastdds ...")
endif()

option(VIEWPLAN_WERROR "Treat warnings in viewplan's own code as errors" OFF)
option(VIEWPLAN_BUILD_TESTS "Build the tests" ON)
option(VIEWPLAN_VIDEOIO
       "Cameras read stereo video files and devices with OpenCV's videoio (--source video:FILE, device:PATH)"
       ON)
set(VIEWPLAN_SANITIZE "" CACHE STRING
    "Sanitizers for the whole build, as for -fsanitize= (e.g. address,undefined); empty for none")
set(VIEWPLAN_PEER_BUILD "" CACHE PATH
    "Build tree of the other DDS vendor; when set, the cross-vendor tests are added")
option(VIEWPLAN_GLUE_O0
       "Compile the services, tools and their tests at -O0, the science libraries and the transport as the build type says: a faster build for a sanitizer tree, its computations still optimized"
       OFF)
set(VIEWPLAN_TEST_DOMAIN_BASE "10" CACHE STRING
    "First DDS domain id the tests of this build tree use (each test takes its own)")
# `viewplan run` without --domain leases a free id from here to 101 (a lock file each, so
# runs never share one); a test's fixed id stays below it, or a run that a test starts
# could lease the domain another test is using (tests/CMakeLists.txt checks).
set(VIEWPLAN_FIRST_LEASED_DOMAIN 70)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Sanitizers must cover every object, generated type support included, so they are the
# one flag set for the whole build.
if(VIEWPLAN_SANITIZE)
  add_compile_options(-fsanitize=${VIEWPLAN_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${VIEWPLAN_SANITIZE})
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(ViewplanWarnings)
include(ViewplanIdl)
include(ViewplanTransport)
include(ViewplanGlueOptimization)

message(STATUS "viewplan: DDS vendor ${VIEWPLAN_DDS}")

# Before every add_subdirectory: a folder's add_test (bench/'s smokes) registers only once
# testing is enabled.
if(VIEWPLAN_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(common)
add_subdirectory(transport)
add_subdirectory(mcap)
add_subdirectory(imaging)
add_subdirectory(services)
add_subdirectory(cli)
add_subdirectory(tools)
add_subdirectory(bench)
# The executables a container image carries, one a line (docker/Dockerfile builds and
# copies these; the compose test copies these from a host's tree): `viewplan`, every
# service's, and the latency probe `viewplan bench latency` runs beside them.
list(TRANSFORM VIEWPLAN_SERVICES PREPEND viewplan_ OUTPUT_VARIABLE service_executables)
list(JOIN service_executables "\n" service_lines)
file(WRITE "${CMAKE_BINARY_DIR}/image_executables.txt"
     "viewplan\n${service_lines}\nviewplan_latency_probe\n")

if(VIEWPLAN_BUILD_TESTS)
  add_subdirectory(tests)
endif()
