// The registry of the run's service classes. Each service's own .cpp registers its kind
// ("camera") with the instances a run can have ("sl", "ot", ...), a factory, as
// rclcpp_components do, and its roster: which of its services a run of a strategy on a
// scenario has, and where in the run's list they stand. An executable knows exactly the
// services it links: a camera process can make only cameras, `viewplan` (which runs them
// all as threads with `--transport inproc`, and starts them as processes) every one, so
// its ServicesOf is the whole run, and `viewplan services` prints it for scripts. A new
// service is one new folder whose .cpp ends with
//   const ServiceRegistration kRegistration{"camera", {"<name>"}, MakeCamera,
//                                           RunStage::kSensing, CameraRoster};
// nothing here names a service. The service libraries are CMake OBJECT libraries, so the
// linker keeps that object even though no code refers to it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "viewplan/core/scenario.hpp"
#include "viewplan/core/strategy.hpp"
#include "viewplan/services/run_settings.hpp"
#include "viewplan/services/service.hpp"
#include "viewplan/transport/transport.hpp"

namespace viewplan::services {

/// One service of a run, as `viewplan run` starts it.
struct ServiceSpec {
  std::string name;                    ///< "camera/wide": also its participant and status name
  std::string executable;              ///< "viewplan_camera"
  std::vector<std::string> arguments;  ///< its own, e.g. {"--name", "wide"}
};

/// Where a kind's services stand in a run's list, which is also the order they start in:
/// along the data flow, the truth first and the results last.
enum class RunStage { kTruth, kSensing, kEstimation, kPlanning, kAssignment, kRecording };

/// The services of one kind that a run of `strategy` on `scenario` has (none: the kind
/// does not take part), e.g. a camera service per camera of the scenario.
using ServiceRoster = std::vector<ServiceSpec> (*)(core::Strategy strategy,
                                                   const core::Scenario& scenario);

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
/// constructed, with where its services stand in a run and which a run has. Registering a
/// kind twice throws std::logic_error.
class ServiceRegistration {
 public:
  ServiceRegistration(std::string kind, std::vector<std::string> instances, ServiceFactory factory,
                      RunStage stage, ServiceRoster roster);
};

/// A roster for a kind that runs once in every run, whatever the strategy (world,
/// estimator, recorder): the service `kind`, executable viewplan_<kind>, no arguments.
template <const char* kKind>
std::vector<ServiceSpec> EveryRun(core::Strategy, const core::Scenario&) {
  return {{kKind, std::string("viewplan_") + kKind, {}}};
}

/// The services of a run of `strategy` on `scenario`, in RunStage order (kinds of one stage
/// in registration order): each registered kind's roster. Only `viewplan` links every
/// kind; throws std::logic_error in an executable that links none.
std::vector<ServiceSpec> ServicesOf(core::Strategy strategy, const core::Scenario& scenario);

/// The service called `name` ("world", "camera/wide", "planner/sl", ...), named and with
/// timing enabled as the settings ask. Throws std::invalid_argument for a name this
/// executable has not registered, listing those it has.
std::unique_ptr<Service> MakeService(const std::string& name, transport::Participant& participant,
                                     const RunSettings& settings, const std::string& out_dir);

/// Every service name this executable can make, in registration order of kinds.
std::vector<std::string> RegisteredServices();

}  // namespace viewplan::services
