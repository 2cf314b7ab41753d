#include "viewplan/services/run_faults.hpp"

#include <iostream>
#include <utility>

namespace viewplan::services {

RunFaults::RunFaults(std::string service, const RunSettings& settings,
                     std::unique_ptr<transport::Participant>& participant)
    : service_(std::move(service)) {
  const transport::FaultSpec spec = transport::ParseFaultSpec(settings.faults);
  if (spec.none()) return;
  auto faulty = transport::WithFaults(std::move(participant), spec);
  faulty_ = faulty.get();
  participant = std::move(faulty);
  std::cerr << service_ << ": faults injected into what it receives: " << Describe(spec) << "\n";
}

RunFaults::~RunFaults() {
  if (faulty_) std::cerr << service_ << ": faults met: " << Describe(faulty_->counts()) << "\n";
}

}  // namespace viewplan::services
