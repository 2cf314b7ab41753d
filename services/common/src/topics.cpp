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

transport::Qos LockstepQos(std::vector<std::string> partitions) {
  transport::Qos qos;
  qos.reliability = transport::Reliability::kReliable;
  qos.durability = transport::Durability::kTransientLocal;
  // A run has 71 instants (143 with 6 per step) plus the prior; Fast DDS 2.9 refuses a
  // keep-last depth above its default 400 samples per instance.
  qos.depth = 256;
  qos.partitions = std::move(partitions);
  return qos;
}

transport::Qos ControlQos() { return transport::QosFor(transport::QosProfile::kLatched); }

transport::Qos ControlReaderQos() {
  transport::Qos qos = ControlQos();
  qos.depth = 64;  // other writers' samples (a stray or hostile one) must not push START out
  return qos;
}

transport::Qos StatusWriterQos() { return transport::QosFor(transport::QosProfile::kLatched); }

transport::Qos StatusReaderQos() {
  transport::Qos qos = transport::QosFor(transport::QosProfile::kLatched);
  qos.depth = 256;  // several services write; none of their states may be overwritten
  return qos;
}

}  // namespace viewplan::services::topics

namespace viewplan::services {

std::vector<ServiceSpec> ServicesOf(core::Strategy strategy) {
  std::vector<ServiceSpec> services = {
      {"world", "viewplan_world", {}},
      {"camera/wide", "viewplan_camera", {"--name", "wide"}},
      {"camera/tele", "viewplan_camera", {"--name", "tele"}},
      {"estimator", "viewplan_estimator", {}},
  };
  if (strategy == core::Strategy::kS3) {
    services.push_back({"planner/sl", "viewplan_planner", {"--task", "sl"}});
    services.push_back({"planner/ot", "viewplan_planner", {"--task", "ot"}});
  } else {
    services.push_back({"planner/decide", "viewplan_planner", {"--task", "decide"}});
  }
  services.push_back({"recorder", "viewplan_recorder", {}});
  return services;
}

}  // namespace viewplan::services
