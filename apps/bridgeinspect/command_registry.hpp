#pragma once
// Each `bridgeinspect` sub-command lives in its own cmd_*.cpp and registers itself here, so
// adding a command never touches another command's file.
//
//   namespace { const bool registered = bi::cli::registerCommand({"gtsp", 30, &setupGtsp}); }
//
// `setup` adds the sub-command to the parent app and returns the function that runs it; that
// function returns the process exit code (bi::ExitCode). It may throw bi::InputError (or any
// std::exception) for bad input; main() turns that into one line on stderr and exit 2.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace bi::cli {

using CommandRunner = std::function<int()>;
using CommandSetup = CommandRunner (*)(CLI::App& parent);

struct CommandSpec {
  std::string name;
  int order = 0;  // position in --help (lower first)
  CommandSetup setup = nullptr;
};

bool registerCommand(CommandSpec spec);
std::vector<CommandSpec>& registeredCommands();

}  // namespace bi::cli
