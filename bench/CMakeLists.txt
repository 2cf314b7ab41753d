# Benchmarks (issue 7): speed is measured here, as ratios within one invocation, never
# asserted in tests. CTest only runs a short smoke to keep them working.
viewplan_glue_optimization()  # cmake/ViewplanGlueOptimization.cmake
find_package(benchmark REQUIRED)
add_executable(viewplan_compute_bench compute_bench.cpp)
target_link_libraries(viewplan_compute_bench PRIVATE viewplan::core benchmark::benchmark)
viewplan_set_warnings(viewplan_compute_bench)

add_test(NAME bench_compute_smoke
  COMMAND viewplan_compute_bench --benchmark_min_time=0.001
          "--benchmark_filter=BM_PlannerDecisionFast|BM_S3PlannersPerInstant/landmarks:4/objects:1/res_decideg:20|BM_EstimatorInstant/landmarks:4")
set_tests_properties(bench_compute_smoke PROPERTIES LABELS bench TIMEOUT 120)

# The scaling benchmark (issue 15): one case per invocation; bench/scaling.sh runs the table.
find_package(CLI11 REQUIRED)
add_executable(viewplan_scaling_bench scaling_bench.cpp)
target_link_libraries(viewplan_scaling_bench PRIVATE viewplan::core CLI11::CLI11)
viewplan_set_warnings(viewplan_scaling_bench)
add_test(NAME bench_scaling_smoke
  COMMAND viewplan_scaling_bench --landmarks 16 --objects 2 --part s3_planners --reps 1
          --resolution 5)
set_tests_properties(bench_scaling_smoke PROPERTIES LABELS bench TIMEOUT 120)

# The image model's cost per measurement, by stage (issue 17).
add_executable(viewplan_image_bench image_bench.cpp)
target_link_libraries(viewplan_image_bench PRIVATE viewplan::imaging benchmark::benchmark)
viewplan_set_warnings(viewplan_image_bench)
# Each stage once, at the detector's fast settings (the whole wide camera's list, with
# libapriltag's slow min_contrast 5, took 25 s of CI in each tree; this takes 6).
add_test(NAME bench_image_smoke
  COMMAND viewplan_image_bench --benchmark_min_time=0.001
          "--benchmark_filter=BM_Geometric/tele:0|BM_ImageStage/tele:0/stage:[0-3]/decimate:1/min_contrast:40")
set_tests_properties(bench_image_smoke PROPERTIES LABELS bench TIMEOUT 120)

# The raw-DDS baseline of `viewplan bench latency` (latency_probe/main.cpp), beside the
# services' executables, where `viewplan` finds it.
add_executable(viewplan_latency_probe latency_probe/main.cpp)
target_link_libraries(viewplan_latency_probe PRIVATE viewplan::runtime)
set_target_properties(viewplan_latency_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${VIEWPLAN_BIN_DIR})
viewplan_set_warnings(viewplan_latency_probe)
add_dependencies(viewplan viewplan_latency_probe)
