viewplan_add_service(estimator)
# Its checkpoint (estimator_checkpoint.hpp): the filters after each instant, for a restart.
target_sources(viewplan_estimator_service PRIVATE estimator_checkpoint.cpp)
