#pragma once
// Runs the built `bridgeinspect` binary and captures its exit code, stdout and stderr, for
// end-to-end tests of the command line.

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

namespace bi::test {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string readWholeFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// `arguments` is appended to the binary's path as is (quote it yourself).
inline CommandResult runCli(const std::string& arguments) {
  static int counter = 0;
  const std::string stem = std::string(::testing::TempDir()) + "bi_cli_" +
                           std::to_string(::getpid()) + "_" + std::to_string(counter++);
  const std::string command = std::string(BI_CLI_PATH) + " " + arguments + " >" + stem +
                              ".out 2>" + stem + ".err </dev/null";
  const int status = std::system(command.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = readWholeFile(stem + ".out");
  result.err = readWholeFile(stem + ".err");
  std::remove((stem + ".out").c_str());
  std::remove((stem + ".err").c_str());
  return result;
}

}  // namespace bi::test
