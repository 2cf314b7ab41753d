viewplan_add_service(recorder)
# run.mcap (mcap_recording.hpp): MCAP container from mcap/, CDR bytes from transport/.
target_sources(viewplan_recorder_service PRIVATE mcap_recording.cpp)
target_link_libraries(viewplan_recorder_service PUBLIC viewplan::mcap)
