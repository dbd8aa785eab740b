// Runs the real dyret-cli (path from DYRET_CLI_PATH) and collects its exit code and output.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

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

}  // namespace dyret::test
