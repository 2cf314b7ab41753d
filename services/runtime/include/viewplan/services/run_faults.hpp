// A service's participant behind the run's --faults (transport/faults.hpp), and the line
// that says what its readers met.
#pragma once

#include <memory>
#include <string>

#include "viewplan/services/run_settings.hpp"
#include "viewplan/transport/faults.hpp"

namespace viewplan::services {

/// Puts `participant` behind the faults of `settings.faults`, when it names any, and, when
/// it goes, says on stderr what the participant's readers met ("camera/wide: faults met:
/// 1520 samples: 1498 delayed, ..."). Declare it after the participant, so that it goes
/// first.
class RunFaults {
 public:
  RunFaults(std::string service, const RunSettings& settings,
            std::unique_ptr<transport::Participant>& participant);
  ~RunFaults();
  RunFaults(const RunFaults&) = delete;
  RunFaults& operator=(const RunFaults&) = delete;

 private:
  std::string service_;
  const transport::FaultInjectingParticipant* faulty_ = nullptr;
};

}  // namespace viewplan::services
