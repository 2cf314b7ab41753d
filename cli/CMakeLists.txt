find_package(nlohmann_json REQUIRED)

# What `viewplan sweep` runs (pure, unit-tested: tests/cli/sweep_plan_test.cpp).
add_library(viewplan_sweep_plan STATIC sweep_plan.cpp)
add_library(viewplan::sweep_plan ALIAS viewplan_sweep_plan)
target_include_directories(viewplan_sweep_plan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(viewplan_sweep_plan PUBLIC viewplan::core)
viewplan_set_warnings(viewplan_sweep_plan)

# The supervisor of a run: starts the services (processes, or threads over the in-memory
# transport, for which the executable must link ${VIEWPLAN_SERVICE_LIBRARIES}), watches
# them, stops them.
add_library(viewplan_supervisor STATIC supervisor.cpp process.cpp)
add_library(viewplan::supervisor ALIAS viewplan_supervisor)
target_include_directories(viewplan_supervisor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(viewplan_supervisor PUBLIC viewplan::runtime)
# The first id it leases, below which the tests' fixed ids stay (the top CMakeLists.txt).
target_compile_definitions(viewplan_supervisor
  PRIVATE VIEWPLAN_FIRST_LEASED_DOMAIN=${VIEWPLAN_FIRST_LEASED_DOMAIN})
viewplan_set_warnings(viewplan_supervisor)

add_executable(viewplan main.cpp bench_latency.cpp compare_runs.cpp sweep.cpp replay.cpp bin_dirs.cpp
                        services_list.cpp compose_file.cpp scenario_command.cpp)
target_link_libraries(viewplan PRIVATE viewplan::supervisor viewplan::sweep_plan viewplan::mcap
                                       ${VIEWPLAN_SERVICE_LIBRARIES} nlohmann_json::nlohmann_json)
set_target_properties(viewplan PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${VIEWPLAN_BIN_DIR})
viewplan_set_warnings(viewplan)
# `viewplan run` starts the services' executables beside it: building it builds them.
foreach(service IN LISTS VIEWPLAN_SERVICES)
  add_dependencies(viewplan viewplan_${service})
endforeach()
# The figures scripts, beside the executables, where `viewplan` looks for them.
configure_file(${PROJECT_SOURCE_DIR}/tools/report/viewplan_figures.py
               ${VIEWPLAN_BIN_DIR}/viewplan_figures.py COPYONLY)
configure_file(${PROJECT_SOURCE_DIR}/tools/report/viewplan_sweep_figures.py
               ${VIEWPLAN_BIN_DIR}/viewplan_sweep_figures.py COPYONLY)
