#include "viewplan/services/service_registry.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "viewplan/core/scenario.hpp"
#include "viewplan/core/walking.hpp"
#include "viewplan/services/joined.hpp"

namespace viewplan::services {

namespace {

struct Kind {
  std::string name;
  std::vector<std::string> instances;
  ServiceFactory factory;
  RunStage stage;
  ServiceRoster roster;
};

// A function-local static: registrations run during static initialisation of other
// translation units, in an order the language does not fix.
std::vector<Kind>& Kinds() {
  static std::vector<Kind> kinds;
  return kinds;
}

// Whether `instance` is one `pattern` names: itself; for "<name>" (a camera's) any name a
// scenario may give a camera; for a pattern ending in "<id>" (planner's "object_<id>") its
// prefix followed by a number.
bool Names(const std::string& pattern, const std::string& instance) {
  static const std::string kId = "<id>";
  if (pattern == "<name>") return core::ValidCameraName(instance);
  if (pattern.size() <= kId.size() ||
      pattern.compare(pattern.size() - kId.size(), kId.size(), kId) != 0) {
    return pattern == instance;
  }
  const std::string prefix = pattern.substr(0, pattern.size() - kId.size());
  if (instance.size() <= prefix.size() || instance.compare(0, prefix.size(), prefix) != 0)
    return false;
  return std::all_of(instance.begin() + static_cast<std::ptrdiff_t>(prefix.size()), instance.end(),
                     [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

ServiceRegistration::ServiceRegistration(std::string kind, std::vector<std::string> instances,
                                         ServiceFactory factory, RunStage stage,
                                         ServiceRoster roster) {
  for (const Kind& known : Kinds()) {
    if (known.name == kind) throw std::logic_error("service kind '" + kind + "' registered twice");
  }
  Kinds().push_back({std::move(kind), std::move(instances), factory, stage, roster});
}

std::vector<ServiceSpec> ServicesOf(core::Strategy strategy, const core::Scenario& scenario) {
  if (Kinds().empty()) throw std::logic_error("ServicesOf: this executable links no service");
  std::vector<const Kind*> kinds;
  for (const Kind& kind : Kinds()) kinds.push_back(&kind);
  std::stable_sort(kinds.begin(), kinds.end(),
                   [](const Kind* a, const Kind* b) { return a->stage < b->stage; });
  std::vector<ServiceSpec> services;
  for (const Kind* kind : kinds) {
    for (ServiceSpec& spec : kind->roster(strategy, scenario)) services.push_back(std::move(spec));
  }
  return services;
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
    const bool known =
        kind.instances.empty()
            ? slash == std::string::npos
            : std::any_of(kind.instances.begin(), kind.instances.end(),
                          [&](const std::string& pattern) { return Names(pattern, instance); });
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
