# Coverage-guided fuzzing of the parsers that take outside input (issue 41): libFuzzer with
# ASan and UBSan, so clang only. A project of its own, built apart from the main tree, so
# that it compiles only what these doors need (the science core, the MCAP reader, the PNG
# reader, the plain wire types with the services' sample checks, the settings parser): scripts/fuzz.sh configures, builds and runs it (docs/reliability.md, "Fuzzing").
cmake_minimum_required(VERSION 3.25)
project(viewplan_fuzz CXX)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "tests/fuzz needs clang (libFuzzer): cmake -DCMAKE_CXX_COMPILER=clang++")
endif()
set(top "${CMAKE_CURRENT_SOURCE_DIR}/../..")
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
list(APPEND CMAKE_MODULE_PATH "${top}/cmake")
include(ViewplanWarnings)
# Every object instrumented for coverage and the sanitizers; libFuzzer's main linked into
# the targets only.
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                    -fno-omit-frame-pointer)
add_link_options(-fsanitize=address,undefined)
add_subdirectory("${top}/common" common)
add_subdirectory("${top}/mcap" mcap)
find_package(PNG REQUIRED)
include(ViewplanOpenCV)
viewplan_find_opencv(core)

# fuzz_<name> from <name>.cpp, linked with `libraries`.
function(viewplan_fuzz_target name)
  add_executable(fuzz_${name} ${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  viewplan_set_warnings(fuzz_${name})
endfunction()
viewplan_fuzz_target(scenario_yaml viewplan::core)
viewplan_fuzz_target(calibration_yaml viewplan::core)
viewplan_fuzz_target(mcap_reader viewplan::mcap)
viewplan_fuzz_target(png_reader PNG::PNG viewplan::opencv_core)

# A wire sample through our CDR decoder and the services' sample checks: the plain wire
# types (generated from idl/ without a DDS vendor) and the sources the checks need (two of
# the runtime's, the transport's vendor-free core for its clock), not the runtime library,
# which links a vendor.
include(ViewplanIdl)
file(GLOB_RECURSE idl_files RELATIVE "${top}/idl" CONFIGURE_DEPENDS "${top}/idl/*.idl")
list(SORT idl_files)
viewplan_add_plain_wire_types(IDL_ROOT "${top}/idl" FILES ${idl_files})
add_library(fuzz_sample_checks STATIC "${top}/services/runtime/src/sample_checks.cpp"
                                      "${top}/services/runtime/src/wire_convert.cpp"
                                      "${top}/transport/src/transport.cpp")
target_include_directories(fuzz_sample_checks PUBLIC "${top}/services/runtime/include"
                                                     "${top}/transport/include")
target_compile_definitions(fuzz_sample_checks PUBLIC VIEWPLAN_SOURCE_DIR="${top}")
target_link_libraries(fuzz_sample_checks PUBLIC viewplan::core viewplan_wire)
viewplan_fuzz_target(wire_samples fuzz_sample_checks)
target_sources(fuzz_png_reader PRIVATE "${top}/services/camera/png_encoding.cpp")
target_include_directories(fuzz_png_reader PRIVATE "${top}/services/camera")

# The settings of a service's command line and environment: the runtime's settings
# sources and what they call (the ROS 2 namespace and distro checks, the fault spec).
find_package(CLI11 REQUIRED)
add_library(fuzz_settings STATIC "${top}/services/runtime/src/setting_options.cpp"
                                 "${top}/services/runtime/src/run_settings.cpp"
                                 "${top}/services/runtime/src/ros_outputs.cpp"
                                 "${top}/services/runtime/src/topics.cpp"
                                 "${top}/transport/src/faults.cpp"
                                 "${top}/transport/src/ros_graph.cpp")
target_link_libraries(fuzz_settings PUBLIC fuzz_sample_checks CLI11::CLI11)
viewplan_fuzz_target(run_settings fuzz_settings)
