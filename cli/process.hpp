// Child processes of the `viewplan` command: the services of a run (supervisor.cpp), the
// runs of a compare, the compares of a sweep, the figures script, the latency probes. The
// one place that starts and waits for processes.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace viewplan::cli {

struct ProcessSpec {
  /// [0] the executable (looked up on PATH when it has no '/'), then its arguments.
  std::vector<std::string> arguments;
  /// Its stdout and stderr go to this file; empty: they are this process's.
  std::string log;
  bool append_to_log = false;  ///< else the log is truncated
  bool quiet = false;          ///< without a log: stdout to /dev/null
  /// Its environment, NAME=value each; none: this process's.
  std::optional<std::vector<std::string>> environment;
};

/// Starts `spec`; its pid. Throws std::runtime_error saying why it could not.
int StartProcess(const ProcessSpec& spec);

/// StartProcess of arguments[0] (looked up on PATH) with the rest as arguments, its stdout
/// (and stderr) to `log` when given, stdout to /dev/null when `quiet`. The pid, or -1.
int Spawn(const std::vector<std::string>& arguments, bool quiet, const std::string& log = "");

/// Waits for `pid`; its exit code, or 128 + the signal that ended it.
int WaitFor(int pid);

/// Runs every command of `commands` (each as Spawn, quiet), at most `jobs` at a time, and
/// calls `on_end(index, exit_code)` as each ends (exit code -1: it could not be started).
/// Once `interrupted`, starts no more, sends SIGTERM to those running and waits for them
/// (without calling on_end); returns false then, else true.
bool RunAtMost(int jobs, const std::vector<std::vector<std::string>>& commands,
               const std::atomic<bool>& interrupted,
               const std::function<void(std::size_t index, int exit_code)>& on_end);

/// The folder of this executable, where its sibling executables and scripts are.
std::string SelfDirectory();

/// The Python for the figure scripts: $VIEWPLAN_PYTHON, else Debian's /usr/bin/python3
/// (python3-matplotlib is installed for it, whatever else is on PATH), else python3.
std::string Python();

/// Runs the figures script `script` (a file beside the executables, copied there by CMake)
/// on results folder `out_dir`; its exit code, which it also reports on stderr when not 0
/// (the tables and CSV files are complete without the figures).
int RunFiguresScript(const std::string& script, const std::string& out_dir);

}  // namespace viewplan::cli
