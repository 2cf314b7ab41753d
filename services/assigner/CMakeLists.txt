viewplan_add_service(assigner)
# Its checkpoint (assigner_checkpoint.hpp): the last assignment, for a restart.
target_sources(viewplan_assigner_service PRIVATE assigner_checkpoint.cpp)
