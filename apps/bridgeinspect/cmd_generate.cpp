// `bridgeinspect generate --seed N [--out FILE]`: a random, valid model-form bridge description,
// the same for the same seed (docs/bridge-format.md, "Generated bridges").

#include <fmt/core.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "bridge/generate.hpp"
#include "command_registry.hpp"
#include "core/exit_codes.hpp"

namespace {

struct GenerateOptions {
  long long seed = 1;
  std::string out;
};

bi::cli::CommandRunner setupGenerate(CLI::App& parent) {
  auto options = std::make_shared<GenerateOptions>();
  CLI::App* command = parent.add_subcommand(
      "generate",
      "Write a random, valid model-form bridge description (YAML), the same for the same seed.\n"
      "The draws cover the format: 1-9 spans of 20-120 m, abutments or columns at the ends, "
      "piers 6-60 m tall, flat, sloping, valley or river-dip terrain, constant or haunched "
      "girders, leaning webs, deck overhangs, grades and vertical curves, any set of faces, "
      "standoffs 3.5-6 m and a launch point beside a pier (docs/bridge-format.md, \"Generated "
      "bridges\"). The file's header comment says what was drawn.\n"
      "Output: the YAML on stdout, or in FILE with --out (its directory is created).\n"
      "Exit codes: 0 written, 2 bad usage or the file cannot be written.");
  command->add_option("--seed", options->seed, "which bridge (any non-negative integer)")
      ->required()
      ->check(CLI::NonNegativeNumber);
  command->add_option("--out", options->out, "write the description here instead of stdout");
  return [options]() {
    const auto bridge = bi::bridge::generateBridge(static_cast<std::uint64_t>(options->seed));
    if (options->out.empty()) {
      fmt::print("{}", bridge.yaml);
      return static_cast<int>(bi::kExitSuccess);
    }
    const std::filesystem::path path(options->out);
    std::error_code ignored;
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ignored);
    std::ofstream file(path);
    file << bridge.yaml;
    file.close();
    if (!file) {
      fmt::print(stderr, "error: {}: cannot write the bridge description\n", options->out);
      return static_cast<int>(bi::kExitBadInput);
    }
    fmt::print(stderr, "generate: {} written to {}\n", bridge.name, options->out);
    return static_cast<int>(bi::kExitSuccess);
  };
}

const bool registered = bi::cli::registerCommand({"generate", 4, &setupGenerate});

}  // namespace
