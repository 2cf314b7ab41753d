// The registry of the run's service classes. Each service's own .cpp registers its kind
// ("camera") with the instances a run can have ("sl", "ot", ...) and a factory, as
// rclcpp_components do, so an executable knows exactly the services it links: a camera
// process can make only cameras, `viewplan` (which runs them all as threads with
// `--transport inproc`) every one. A new service is one new folder whose .cpp ends with
//   const ServiceRegistration kRegistration{"camera", {"<name>"}, MakeCamera};
// nothing here names a service. The service libraries are CMake OBJECT libraries, so the
// linker keeps that object even though no code refers to it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "viewplan/services/run_settings.hpp"
#include "viewplan/services/service.hpp"
#include "viewplan/transport/transport.hpp"

namespace viewplan::services {

/// What a factory gets: where to talk, the run, and which instance of its kind it makes.
struct ServiceContext {
  transport::Participant& participant;
  const RunSettings& settings;
  std::string instance;  // "" for a kind with one instance (world, estimator, recorder)
  std::string out_dir;   // the run's results folder (the recorder's)
};
using ServiceFactory = std::unique_ptr<Service> (*)(const ServiceContext& context);

/// Registers `kind` with its instances (none: the kind is one service named `kind`; else
/// services "kind/instance"; an instance ending in "<id>" names every instance of its
/// prefix followed by a number, S4's "object_<id>" planners; "<name>" every name a camera
/// may have, which the factory checks against the scenario) when the static object is
/// constructed. Registering a kind twice throws std::logic_error.
class ServiceRegistration {
 public:
  ServiceRegistration(std::string kind, std::vector<std::string> instances, ServiceFactory factory);
};

/// The service called `name` ("world", "camera/wide", "planner/sl", ...), named and with
/// timing enabled as the settings ask. Throws std::invalid_argument for a name this
/// executable has not registered, listing those it has.
std::unique_ptr<Service> MakeService(const std::string& name, transport::Participant& participant,
                                     const RunSettings& settings, const std::string& out_dir);

/// Every service name this executable can make, in registration order of kinds.
std::vector<std::string> RegisteredServices();

}  // namespace viewplan::services
