# Coverage-guided fuzzing of the parsers that take outside input (issue 41): libFuzzer with
# ASan and UBSan, so clang only. A project of its own, built apart from the main tree, so
# that it compiles only what these doors need (the science core, the MCAP reader, the PNG
# reader): scripts/fuzz.sh configures, builds and runs it (docs/reliability.md, "Fuzzing").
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
target_sources(fuzz_png_reader PRIVATE "${top}/services/camera/png_encoding.cpp")
target_include_directories(fuzz_png_reader PRIVATE "${top}/services/camera")
