// bridgeinspect: the command-line front end. Thin by design: it parses arguments and calls the
// libraries; every sub-command is a cmd_*.cpp that registers itself (command_registry.hpp).

#include <algorithm>
#include <cstdio>
#include <exception>
#include <map>

#include <fmt/core.h>

#include "command_registry.hpp"
#include "core/exit_codes.hpp"
#include "core/input_error.hpp"

namespace bi::cli {

std::vector<CommandSpec>& registeredCommands() {
  static std::vector<CommandSpec> commands;
  return commands;
}

bool registerCommand(CommandSpec spec) {
  registeredCommands().push_back(std::move(spec));
  return true;
}

}  // namespace bi::cli

int main(int argc, char** argv) {
  CLI::App app{
      "bridgeinspect — plan, rehearse and fly autonomous UAV inspections of box girder "
      "bridges with two 2D LiDARs (no GPS, no compass).\n"
      "Units: metres, seconds; angles in degrees only where an option's name says so.\n"
      "Exit codes: 0 success, 1 mission or solve failed, 2 bad input or usage."};
  app.set_version_flag("--version", std::string("bridgeinspect ") + BI_VERSION);
  app.require_subcommand(1);

  auto commands = bi::cli::registeredCommands();
  std::sort(commands.begin(), commands.end(),
            [](const auto& a, const auto& b) { return a.order < b.order; });
  std::map<std::string, bi::cli::CommandRunner> runners;
  for (const auto& command : commands) runners[command.name] = command.setup(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    // CLI11 returns 0 for --help/--version and its own codes for usage errors; ours is 2.
    return code == 0 ? bi::kExitSuccess : bi::kExitBadInput;
  }

  try {
    for (const auto* sub : app.get_subcommands()) {
      const auto found = runners.find(sub->get_name());
      if (found != runners.end()) return found->second();
    }
    return bi::kExitBadInput;
  } catch (const bi::InputError& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return bi::kExitBadInput;
  } catch (const std::exception& error) {
    // Not bad input we recognised: a failure of ours. Say so rather than crash.
    std::fprintf(stderr, "error: internal: %s\n", error.what());
    return bi::kExitFailure;
  }
}
