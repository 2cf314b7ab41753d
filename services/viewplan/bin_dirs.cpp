#include "bin_dirs.hpp"

#include <stdexcept>

#include "viewplan/services/topics.hpp"

namespace viewplan::cli {

namespace {

/// "camera/wide" -> "camera"; a service without an instance is its own kind.
std::string KindOf(const std::string& service) { return service.substr(0, service.find('/')); }

std::string ValidNames(const std::vector<services::ServiceSpec>& services) {
  std::string names, kinds;
  for (const services::ServiceSpec& spec : services) {
    names += (names.empty() ? "" : ", ") + spec.name;
    const std::string kind = KindOf(spec.name);
    if (kind != spec.name && kinds.find(kind) == std::string::npos) {
      kinds += (kinds.empty() ? "" : ", ") + kind;
    }
  }
  return names + " (or a kind: " + kinds + ")";
}

}  // namespace

std::map<std::string, std::string> BinDirsFor(core::Strategy strategy,
                                              const std::vector<std::string>& entries) {
  const std::vector<services::ServiceSpec> services = services::ServicesOf(strategy);
  std::map<std::string, std::string> by_kind, by_service;
  for (const std::string& entry : entries) {
    const auto equals = entry.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == entry.size()) {
      throw std::invalid_argument("--bin-dir-for wants SERVICE=DIR, got '" + entry + "'");
    }
    const std::string name = entry.substr(0, equals), dir = entry.substr(equals + 1);
    bool known = false;
    for (const services::ServiceSpec& spec : services) {
      if (spec.name == name) by_service[name] = dir, known = true;
      if (KindOf(spec.name) == name && spec.name != name) by_kind[name] = dir, known = true;
    }
    if (!known) {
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
