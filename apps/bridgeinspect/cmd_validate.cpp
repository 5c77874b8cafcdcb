// `bridgeinspect validate FILE`: checks a bridge description and says what is wrong or that it
// is fine, with a one-line summary of what was found.

#include <fmt/core.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "bridge/load.hpp"
#include "command_registry.hpp"
#include "core/exit_codes.hpp"
#include "core/input_error.hpp"

namespace {

struct ValidateOptions {
  std::string file;
  bool json = false;
};

std::string summary(const bi::bridge::LoadedBridge& bridge) {
  int counts[4] = {0, 0, 0, 0};
  for (const auto& s : bridge.surfaces.surfaces) ++counts[static_cast<int>(s.kind)];
  const std::string surfaces = fmt::format(
      "{} surfaces ({} girder, {} column, {} bottom, {} top)", bridge.surfaces.surfaces.size(),
      counts[0], counts[1], counts[2], counts[3]);
  if (bridge.model) {
    const auto& m = *bridge.model;
    const auto bounds = m.bounds();
    return fmt::format("model form, {} supports ({} columns), {} spans, {:.1f} m long, {}, {} "
                       "solid triangles",
                       m.supports.size(), m.columnCount(), m.spanCount(),
                       m.girderEndX() - m.girderStartX(), surfaces,
                       bridge.solids ? bridge.solids->mesh.size() : 0) +
           fmt::format(", bounds z {:.1f}..{:.1f} m", bounds.min.z(), bounds.max.z());
  }
  return fmt::format("photo form, {}, scale {:.4g} m/px", surfaces,
                     bridge.photo_m_per_px.value_or(0.0));
}

bi::cli::CommandRunner setupValidate(CLI::App& parent) {
  auto options = std::make_shared<ValidateOptions>();
  CLI::App* command = parent.add_subcommand(
      "validate",
      "Check a bridge description without planning anything.\n"
      "Input: FILE, a bridge description in YAML, either form (3D model or side-view photo; "
      "see docs/bridge-format.md).\n"
      "Output: 'FILE: ok: <summary>' (form, supports, spans, length, surfaces by kind) on "
      "stdout, or one line 'FILE:LINE:COL: what is wrong' on stderr. With --json: "
      "{\"file\",\"ok\":true|false,\"summary\"|\"error\":{\"line\",\"column\",\"field\",\"message\"}} on "
      "stdout.\n"
      "Exit codes: 0 the file is fine, 2 it is not (or cannot be read).");
  command->add_option("FILE", options->file, "bridge description (YAML)")->required();
  command->add_flag("--json", options->json, "print JSON instead of text");
  return [options]() {
    try {
      const auto bridge = bi::bridge::loadBridge(options->file);
      if (options->json) {
        fmt::print("{}\n", nlohmann::json{{"file", options->file},
                                          {"ok", true},
                                          {"name", bridge.name},
                                          {"summary", summary(bridge)}}
                               .dump());
      } else {
        fmt::print("{}: ok: {}: {}\n", options->file, bridge.name, summary(bridge));
      }
      return static_cast<int>(bi::kExitSuccess);
    } catch (const bi::InputError& error) {
      if (!options->json) throw;  // main prints the one-line message and exits 2
      fmt::print("{}\n", nlohmann::json{{"file", options->file},
                                        {"ok", false},
                                        {"error",
                                         {{"line", error.where().line},
                                          {"column", error.where().column},
                                          {"field", error.field()},
                                          {"message", error.message()},
                                          {"text", error.what()}}}}
                             .dump());
      std::fprintf(stderr, "error: %s\n", error.what());
      return static_cast<int>(bi::kExitBadInput);
    }
  };
}

const bool registered = bi::cli::registerCommand({"validate", 5, &setupValidate});

}  // namespace
