#include "viewplan/services/topics.hpp"

namespace viewplan::services::topics {

std::string CameraCommand(const std::string& camera) {
  return "rt/viewplan/camera/" + camera + "/command";
}

std::string CameraMeasurement(const std::string& camera) {
  return "rt/viewplan/camera/" + camera + "/measurement";
}

// The QoS values are transport's table (QosFor); here only which topic takes which.
transport::Qos LockstepQos(std::vector<std::string> partitions) {
  return transport::QosFor(transport::QosProfile::kLockstep, std::move(partitions));
}

int LockstepHistory() { return LockstepQos().depth; }

transport::Qos ControlQos() { return transport::QosFor(transport::QosProfile::kLatched); }

transport::Qos ControlReaderQos() {
  return transport::QosFor(transport::QosProfile::kSharedLatched);
}

transport::Qos StatusWriterQos() { return transport::QosFor(transport::QosProfile::kLatched); }

transport::Qos StatusReaderQos() {
  return transport::QosFor(transport::QosProfile::kSharedLatched);
}

}  // namespace viewplan::services::topics

namespace viewplan::services {

std::string ObjectPlannerName(std::uint32_t object) { return "object_" + std::to_string(object); }

}  // namespace viewplan::services
