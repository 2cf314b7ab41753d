#include "process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <iostream>

extern char** environ;

namespace viewplan::cli {

int Spawn(const std::vector<std::string>& arguments, bool quiet, const std::string& log) {
  std::vector<char*> argv;
  std::vector<std::string> copy = arguments;
  for (std::string& argument : copy) argv.push_back(argument.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!log.empty()) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  } else if (quiet) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  }
  pid_t pid = 0;
  const int error = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) return -1;
  return pid;
}

int WaitFor(int pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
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
