find_package(CLI11 REQUIRED)
add_executable(viewplan_montecarlo main.cpp)
target_link_libraries(viewplan_montecarlo PRIVATE viewplan::core viewplan::imaging CLI11::CLI11)
viewplan_set_warnings(viewplan_montecarlo)
