viewplan_glue_optimization()  # cmake/ViewplanGlueOptimization.cmake
add_subdirectory(montecarlo)
add_subdirectory(image_error)
add_subdirectory(calibration_check)
