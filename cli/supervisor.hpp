// Runs one strategy on one seed: starts every service (as OS processes over DDS, or as
// threads over the in-memory transport), waits until all are READY, sends START, shows
// progress, and sends STOP when every service is DONE. If a service fails, times out or
// dies, it stops the others, names the service, and leaves no run file that looks
// complete.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <string>

#include "viewplan/services/run_settings.hpp"

namespace viewplan::cli {

enum class TransportKind { kDds, kInProcess };

struct SupervisorOptions {
  services::RunSettings settings;
  TransportKind transport = TransportKind::kDds;
  std::string out_dir;
  /// Where the service executables are (DDS runs): by default the supervisor's own folder.
  std::string bin_dir;
  /// Per service name ("camera/tele"), another folder to take its executable from: a
  /// mixed-vendor run takes some services from a tree built with the other vendor.
  std::map<std::string, std::string> bin_dir_for;
  std::chrono::milliseconds start_timeout{30000};
  /// false: start no service; supervise the ones started elsewhere (one container each,
  /// deploy/docker-compose.yml) that report on `settings.domain`. DDS only.
  bool launch_services = true;
  /// Print a progress line (instants done) to stderr.
  bool progress = false;
  /// Real time, services as processes: how many times a camera, planner or estimator that
  /// dies before the run is over is started again (each restart said on stderr and counted
  /// in the run's message); 0: a death ends the run, as it always does in lockstep, and as
  /// the world's or the recorder's always does.
  int restarts = 0;
  /// How long a dead service stays down before it is started again.
  std::chrono::milliseconds restart_delay{500};
  /// DDS Security (DDS only): a folder made by deploy/security/make-security.sh. Every
  /// process then gets its own identity's configuration (SecurityEnvironment).
  std::string security_dir;
};

/// The identity of a service in a DDS Security profile: "camera/wide" -> "camera-wide".
std::string SecurityIdentity(const std::string& service);
/// The environment that gives a process `identity`'s DDS Security configuration, for
/// either vendor: CYCLONEDDS_URI (after the configuration already there, if any) and
/// FASTRTPS_DEFAULT_PROFILES_FILE. Throws std::invalid_argument naming the file when the
/// profile has no such identity.
std::vector<std::string> SecurityEnvironment(const std::string& security_dir,
                                             const std::string& identity);

struct RunOutcome {
  int exit_code = 0;    ///< 0: the run's files are complete
  std::string message;  ///< what happened, naming the service on failure
  /// CPU time (user + system, seconds) of each service process of a complete run; empty
  /// for an in-process run.
  std::map<std::string, double> cpu_seconds;
};

RunOutcome SuperviseRun(const SupervisorOptions& options, const std::atomic<bool>& interrupted);

/// A domain id in 70..101 that no other `viewplan run` on this machine holds (a lock file
/// in /tmp is kept while `holder` lives). Throws std::runtime_error if all are taken.
struct DomainLease {
  std::uint32_t domain = 0;
  int fd = -1;
  DomainLease() = default;
  DomainLease(const DomainLease&) = delete;
  DomainLease& operator=(const DomainLease&) = delete;
  DomainLease(DomainLease&& other) noexcept : domain(other.domain), fd(other.fd) { other.fd = -1; }
  ~DomainLease();
};
DomainLease LeaseFreeDomain();

}  // namespace viewplan::cli
