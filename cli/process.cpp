#include "process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <stdexcept>

namespace viewplan::cli {

int StartProcess(const ProcessSpec& spec) {
  std::vector<std::string> arguments = spec.arguments;
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  std::vector<std::string> environment = spec.environment.value_or(std::vector<std::string>());
  std::vector<char*> envp;
  for (std::string& variable : environment) envp.push_back(variable.data());
  envp.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!spec.log.empty()) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, spec.log.c_str(),
                                     O_WRONLY | O_CREAT | (spec.append_to_log ? O_APPEND : O_TRUNC),
                                     0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  } else if (spec.quiet) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  }
  pid_t pid = 0;
  const int error = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(),
                                 spec.environment ? envp.data() : environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) throw std::runtime_error(std::strerror(error));
  return pid;
}

int Spawn(const std::vector<std::string>& arguments, bool quiet, const std::string& log) {
  try {
    return StartProcess({arguments, log, false, quiet, std::nullopt});
  } catch (const std::runtime_error&) {
    return -1;
  }
}

int WaitFor(int pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

bool RunAtMost(int jobs, const std::vector<std::vector<std::string>>& commands,
               const std::atomic<bool>& interrupted,
               const std::function<void(std::size_t index, int exit_code)>& on_end) {
  std::map<int, std::size_t> running;  // pid -> index
  std::size_t next = 0;
  while (next < commands.size() || !running.empty()) {
    while (!interrupted && running.size() < static_cast<std::size_t>(jobs) &&
           next < commands.size()) {
      const std::size_t index = next++;
      const int pid = Spawn(commands[index], /*quiet=*/true);
      if (pid < 0) {
        on_end(index, -1);
      } else {
        running[pid] = index;
      }
    }
    if (interrupted) break;
    if (running.empty()) continue;
    int status = 0;
    const int pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    const auto found = running.find(pid);
    if (found == running.end()) continue;
    const std::size_t index = found->second;
    running.erase(found);
    on_end(index, WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status));
  }
  if (!interrupted) return true;
  for (const auto& [pid, index] : running) kill(pid, SIGTERM);
  for (const auto& [pid, index] : running) WaitFor(pid);
  return false;
}

std::string SelfDirectory() {
  return std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
}

std::string Python() {
  if (const char* python = std::getenv("VIEWPLAN_PYTHON")) return python;
  return access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3";
}

int RunFiguresScript(const std::string& script, const std::string& out_dir) {
  const std::string path = (std::filesystem::path(SelfDirectory()) / script).string();
  std::cout.flush();
  const int pid = Spawn({Python(), path, out_dir}, false);
  const int code = pid < 0 ? 127 : WaitFor(pid);
  if (code != 0) {
    std::cerr << "viewplan: the figures were not made (" << path << " exited with " << code
              << "); the tables and CSV files are complete\n";
  }
  return code;
}

}  // namespace viewplan::cli
