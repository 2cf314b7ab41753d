viewplan_glue_optimization()  # cmake/ViewplanGlueOptimization.cmake
add_subdirectory(montecarlo)
add_subdirectory(image_error)
add_subdirectory(calibration_check)
# Two processes exchange ticks over the configured vendor (a transport smoke test).
add_subdirectory(transport_demo)
