// Child processes of the `viewplan` command: the figures script, the latency probes.
#pragma once

#include <string>
#include <vector>

namespace viewplan::cli {

/// Starts arguments[0] (looked up on PATH) with the rest as arguments. Its stdout (and
/// stderr) go to `log` when given, stdout to /dev/null when `quiet`. Returns the pid, or -1.
int Spawn(const std::vector<std::string>& arguments, bool quiet, const std::string& log = "");

/// Waits for `pid`; its exit code, or 128 + the signal that ended it.
int WaitFor(int pid);

}  // namespace viewplan::cli
