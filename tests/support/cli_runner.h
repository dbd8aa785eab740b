// Runs the real dyret-cli (path from DYRET_CLI_PATH) and collects its exit code and output.
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

#include "tests/support/test_paths.h"

namespace dyret::test {

struct CliRun {
  int exit_code;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// `args` as a shell would split them; stdin is /dev/null.
inline CliRun cli(const std::string& args) {
  // Tests run in parallel processes: each gets its own scratch folder.
  static const auto dir = scratchDir("cli-" + std::to_string(getpid()));
  const auto out = dir / "out.txt";
  const auto err = dir / "err.txt";
  const std::string command = std::string(DYRET_CLI_PATH) + " " + args + " >" + out.string() +
                              " 2>" + err.string() + " </dev/null";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

/// Starts dyret-cli with `args` in the background: stdin /dev/null, stdout and stderr to files.
inline pid_t spawnCli(const std::vector<std::string>& args, const std::filesystem::path& out,
                      const std::filesystem::path& err = "/dev/null") {
  std::vector<std::string> copy = args;
  std::string program = DYRET_CLI_PATH;
  std::vector<char*> argv{program.data()};
  for (auto& a : copy) {
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

}  // namespace dyret::test
