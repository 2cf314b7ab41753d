#include "viewplan/services/service_registry.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "viewplan/core/walking.hpp"
#include "viewplan/services/joined.hpp"

namespace viewplan::services {

namespace {

struct Kind {
  std::string name;
  std::vector<std::string> instances;
  ServiceFactory factory;
};

// A function-local static: registrations run during static initialisation of other
// translation units, in an order the language does not fix.
std::vector<Kind>& Kinds() {
  static std::vector<Kind> kinds;
  return kinds;
}

}  // namespace

ServiceRegistration::ServiceRegistration(std::string kind, std::vector<std::string> instances,
                                         ServiceFactory factory) {
  for (const Kind& known : Kinds()) {
    if (known.name == kind) throw std::logic_error("service kind '" + kind + "' registered twice");
  }
  Kinds().push_back({std::move(kind), std::move(instances), factory});
}

std::vector<std::string> RegisteredServices() {
  std::vector<std::string> names;
  for (const Kind& kind : Kinds()) {
    if (kind.instances.empty()) names.push_back(kind.name);
    for (const std::string& instance : kind.instances) names.push_back(kind.name + "/" + instance);
  }
  return names;
}

std::unique_ptr<Service> MakeService(const std::string& name, transport::Participant& participant,
                                     const RunSettings& settings, const std::string& out_dir) {
  const std::size_t slash = name.find('/');
  const std::string kind_name = name.substr(0, slash);
  const std::string instance = slash == std::string::npos ? "" : name.substr(slash + 1);
  for (const Kind& kind : Kinds()) {
    if (kind.name != kind_name) continue;
    const bool known = kind.instances.empty()
                           ? slash == std::string::npos
                           : std::find(kind.instances.begin(), kind.instances.end(), instance) !=
                                 kind.instances.end();
    if (!known) break;
    std::unique_ptr<Service> service = kind.factory({participant, settings, instance, out_dir});
    service->set_name(name);
    if (!settings.timing_dir.empty()) {
      service->EnableTiming(core::Schedule(settings.scenario.walk).size());
    }
    return service;
  }
  throw std::invalid_argument("unknown service '" + name +
                              "' (this executable has: " + Joined(RegisteredServices()) + ")");
}

}  // namespace viewplan::services
