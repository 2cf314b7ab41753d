find_package(CLI11 REQUIRED)
add_executable(viewplan_transport_demo main.cpp)
target_link_libraries(viewplan_transport_demo PRIVATE viewplan::transport CLI11::CLI11)
viewplan_set_warnings(viewplan_transport_demo)
