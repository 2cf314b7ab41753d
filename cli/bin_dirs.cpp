#include "bin_dirs.hpp"

#include <algorithm>
#include <stdexcept>

#include "viewplan/services/joined.hpp"
#include "viewplan/services/service_registry.hpp"
#include "viewplan/services/topics.hpp"

namespace viewplan::cli {

namespace {

/// "camera/wide" -> "camera"; a service without an instance is its own kind.
std::string KindOf(const std::string& service) { return service.substr(0, service.find('/')); }

/// The kinds that have instances ("camera", "planner"), in the run's order.
std::vector<std::string> KindsOf(const std::vector<services::ServiceSpec>& services) {
  std::vector<std::string> kinds;
  for (const services::ServiceSpec& spec : services) {
    const std::string kind = KindOf(spec.name);
    if (kind != spec.name && std::find(kinds.begin(), kinds.end(), kind) == kinds.end()) {
      kinds.push_back(kind);
    }
  }
  return kinds;
}

std::string ValidNames(const std::vector<services::ServiceSpec>& services) {
  std::vector<std::string> names;
  for (const services::ServiceSpec& spec : services) names.push_back(spec.name);
  return services::Joined(names) + " (or a kind: " + services::Joined(KindsOf(services)) + ")";
}

}  // namespace

std::map<std::string, std::string> BinDirsFor(core::Strategy strategy,
                                              const core::Scenario& scenario,
                                              const std::vector<std::string>& entries) {
  const std::vector<services::ServiceSpec> services = services::ServicesOf(strategy, scenario);
  const std::vector<std::string> kinds = KindsOf(services);
  std::map<std::string, std::string> by_kind, by_service;
  for (const std::string& entry : entries) {
    const auto equals = entry.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == entry.size()) {
      throw std::invalid_argument("--bin-dir-for wants SERVICE=DIR, got '" + entry + "'");
    }
    const std::string name = entry.substr(0, equals), dir = entry.substr(equals + 1);
    if (std::find(kinds.begin(), kinds.end(), name) != kinds.end()) {
      by_kind[name] = dir;
    } else if (std::any_of(services.begin(), services.end(),
                           [&](const services::ServiceSpec& spec) { return spec.name == name; })) {
      by_service[name] = dir;
    } else {
      throw std::invalid_argument("--bin-dir-for " + entry + ": no service '" + name +
                                  "' in this run; its services are " + ValidNames(services));
    }
  }
  std::map<std::string, std::string> dirs;
  for (const services::ServiceSpec& spec : services) {
    if (const auto own = by_service.find(spec.name); own != by_service.end()) {
      dirs[spec.name] = own->second;
    } else if (const auto kind = by_kind.find(KindOf(spec.name)); kind != by_kind.end()) {
      dirs[spec.name] = kind->second;
    }
  }
  return dirs;
}

}  // namespace viewplan::cli
