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

std::vector<ServiceSpec> ServicesOf(core::Strategy strategy, const core::Scenario& scenario) {
  std::vector<ServiceSpec> services = {{"world", "viewplan_world", {}}};
  for (const core::StereoCameraConfig& camera : scenario.cameras) {
    services.push_back({"camera/" + camera.name, "viewplan_camera", {"--name", camera.name}});
  }
  services.push_back({"estimator", "viewplan_estimator", {}});
  const core::Planning planning = core::TraitsOf(strategy).planning;
  if (planning == core::Planning::kPerCamera) {
    services.push_back({"planner/sl", "viewplan_planner", {"--task", "sl"}});
    services.push_back({"planner/ot", "viewplan_planner", {"--task", "ot"}});
  } else if (planning == core::Planning::kAssigned) {
    services.push_back({"planner/sl", "viewplan_planner", {"--task", "sl"}});
    for (const std::uint32_t object : core::MovingObjects(scenario)) {
      const std::string task = ObjectPlannerName(object);
      services.push_back({"planner/" + task, "viewplan_planner", {"--task", task}});
    }
    services.push_back({"assigner", "viewplan_assigner", {}});
  } else {
    services.push_back({"planner/decide", "viewplan_planner", {"--task", "decide"}});
  }
  services.push_back({"recorder", "viewplan_recorder", {}});
  return services;
}

}  // namespace viewplan::services
