viewplan_add_service(recorder)
# The run's three files, written as the run goes (run_files.hpp).
find_package(nlohmann_json REQUIRED)
target_sources(viewplan_recorder_service PRIVATE run_files.cpp)
target_link_libraries(viewplan_recorder_service PRIVATE nlohmann_json::nlohmann_json)
# run.mcap (mcap_recording.hpp): MCAP container from mcap/, CDR bytes from transport/.
target_sources(viewplan_recorder_service PRIVATE mcap_recording.cpp)
target_link_libraries(viewplan_recorder_service PUBLIC viewplan::mcap)
