#pragma once
// Process exit codes shared by every `bridgeinspect` command.
namespace bi {
enum ExitCode : int {
  kExitSuccess = 0,    // the command did what was asked
  kExitFailure = 1,    // a mission or a solve failed (e.g. infeasible, aborted mission)
  kExitBadInput = 2,   // bad input or usage: a malformed file, an unknown option
};
}  // namespace bi
