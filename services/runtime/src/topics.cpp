#include "viewplan/services/topics.hpp"

namespace viewplan::services::topics {

const char* CameraName(core::CameraRole role) {
  return role == core::CameraRole::kWide ? "wide" : "tele";
}

std::string CameraCommand(core::CameraRole role) {
  return std::string("rt/viewplan/camera/") + CameraName(role) + "/command";
}

std::string CameraMeasurement(core::CameraRole role) {
  return std::string("rt/viewplan/camera/") + CameraName(role) + "/measurement";
}

// The QoS values are transport's table (QosFor); here only which topic takes which.
transport::Qos LockstepQos(std::vector<std::string> partitions) {
  return transport::QosFor(transport::QosProfile::kLockstep, std::move(partitions));
}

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
  std::vector<ServiceSpec> services = {
      {"world", "viewplan_world", {}},
      {"camera/wide", "viewplan_camera", {"--name", "wide"}},
      {"camera/tele", "viewplan_camera", {"--name", "tele"}},
      {"estimator", "viewplan_estimator", {}},
  };
  if (strategy == core::Strategy::kS3) {
    services.push_back({"planner/sl", "viewplan_planner", {"--task", "sl"}});
    services.push_back({"planner/ot", "viewplan_planner", {"--task", "ot"}});
  } else if (strategy == core::Strategy::kS4) {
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
