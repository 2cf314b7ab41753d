// `viewplan run --bin-dir-for SERVICE=DIR`: which folder each service's executable comes
// from (mixed-vendor runs). SERVICE is a service of the run ("camera/wide") or a kind of
// them ("camera": every camera); an instance's own entry wins over its kind's.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "viewplan/core/scenario.hpp"

namespace viewplan::cli {

/// Service name -> folder, for the services of a run of `strategy` on `scenario`. Throws
/// std::invalid_argument, naming the valid services and kinds, for an entry that is not
/// SERVICE=DIR or names no service of the run.
std::map<std::string, std::string> BinDirsFor(core::Strategy strategy,
                                              const core::Scenario& scenario,
                                              const std::vector<std::string>& entries);

}  // namespace viewplan::cli
