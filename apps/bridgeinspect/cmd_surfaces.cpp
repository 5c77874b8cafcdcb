// `bridgeinspect surfaces FILE [--json]`: the inspection surfaces of a bridge description.

#include <fmt/core.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "bridge/load.hpp"
#include "command_registry.hpp"
#include "core/exit_codes.hpp"

namespace {

struct SurfacesOptions {
  std::string file;
  bool json = false;
  bool pretty = false;
};

nlohmann::json toJson(const bi::geometry::Vec3& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json surfacesJson(const bi::bridge::LoadedBridge& bridge) {
  nlohmann::json surfaces = nlohmann::json::array();
  for (const auto& s : bridge.surfaces.surfaces) {
    nlohmann::json polygon = nlohmann::json::array();
    for (const auto& v : s.polygon.vertices) polygon.push_back(toJson(v));
    nlohmann::json nodes = nlohmann::json::array();
    for (const auto& n : s.nodes) nodes.push_back({{"id", n.id}, {"position", toJson(n.position)}});
    nlohmann::json routines = nlohmann::json::object();
    for (std::size_t i = 0; i < 2; ++i) {
      routines[std::string(toString(s.routines[i]))] = {{"from", s.nodes[i].id},
                                                        {"to", s.nodes[1 - i].id}};
    }
    surfaces.push_back({{"id", s.id},
                        {"kind", toString(s.kind)},
                        {"face", toString(s.face)},
                        {"index_along_bridge", s.index_along_bridge},
                        {"standoff_m", s.standoff_m},
                        {"outward_normal", toJson(s.outward_normal)},
                        {"area_m2", s.polygon.area()},
                        {"polygon", polygon},
                        {"nodes", nodes},
                        {"routines", routines},
                        {"slab_edges_m", s.slab_edges ? nlohmann::json{{"left", s.slab_edges->left_m},
                                                                       {"right", s.slab_edges->right_m}}
                                                      : nlohmann::json(nullptr)}});
  }
  nlohmann::json out = {{"bridge", bridge.name},
                        {"file", bridge.source_path},
                        {"form", bridge.form == bi::bridge::DescriptionForm::Model ? "model" : "photo"},
                        {"from_model", bridge.surfaces.from_model},
                        {"surfaces", surfaces}};
  if (bridge.launch) out["launch"] = toJson(*bridge.launch);
  if (bridge.photo_m_per_px) out["photo_m_per_px"] = *bridge.photo_m_per_px;
  return out;
}

void printTable(const bi::bridge::LoadedBridge& bridge) {
  fmt::print("{}: {} surfaces ({} form{})\n", bridge.name, bridge.surfaces.surfaces.size(),
             bridge.form == bi::bridge::DescriptionForm::Model ? "model" : "photo",
             bridge.photo_m_per_px ? fmt::format(", {:.4g} m/px", *bridge.photo_m_per_px) : "");
  fmt::print("{:<9} {:<7} {:<6} {:>8}  {:<30} {:<30} {}\n", "id", "kind", "face", "area m2",
             "node 1 (x, y, z) m", "node 2 (x, y, z) m", "routines (from->to)");
  for (const auto& s : bridge.surfaces.surfaces) {
    auto node = [](const bi::bridge::Node& n) {
      return fmt::format("{:>3}: ({:.2f}, {:.2f}, {:.2f})", n.id, n.position.x(), n.position.y(),
                         n.position.z());
    };
    const std::string edges =
        s.slab_edges ? fmt::format("; slab edges {:.2f} m left, {:.2f} m right",
                                   s.slab_edges->left_m, s.slab_edges->right_m)
                     : std::string();
    fmt::print("{:<9} {:<7} {:<6} {:>8.1f}  {:<30} {:<30} {} {}->{}, {} {}->{}{}\n", s.id,
               toString(s.kind), toString(s.face), s.polygon.area(), node(s.nodes[0]),
               node(s.nodes[1]), toString(s.routines[0]), s.nodes[0].id, s.nodes[1].id,
               toString(s.routines[1]), s.nodes[1].id, s.nodes[0].id, edges);
  }
  if (bridge.launch) {
    fmt::print("launch: ({:.2f}, {:.2f}, {:.2f}) m\n", bridge.launch->x(), bridge.launch->y(),
               bridge.launch->z());
  }
}

bi::cli::CommandRunner setupSurfaces(CLI::App& parent) {
  auto options = std::make_shared<SurfacesOptions>();
  CLI::App* command = parent.add_subcommand(
      "surfaces",
      "List the inspection surfaces of a bridge description.\n"
      "Input: FILE, a bridge description in YAML, either form (3D model or side-view photo; "
      "see docs/bridge-format.md). Lengths in metres.\n"
      "Output: one row per surface: id (A, B, ... along the bridge on the right face; L-, BOT-, "
      "TOP- prefixes for the left face, soffit and deck), kind (girder, column, bottom, top), "
      "face, area, its two entry/exit nodes at standoff (world frame x along the bridge, y to the "
      "left, z up, metres) and the routine that sweeps it in each direction (GR/GL, CU/CD, "
      "BR/BL, TR/TL). With --json: {\"surfaces\":[{\"id\",\"kind\",\"face\",\"polygon\":[[x,y,z],...],"
      "\"nodes\":[{\"id\",\"position\"},...],\"routines\":{\"GR\":{\"from\",\"to\"},...},"
      "\"slab_edges_m\":{\"left\",\"right\"} or null (soffit and deck: the sweep line's "
      "distances to the slab's +y and -y edges, m),...}],...}.\n"
      "Exit codes: 0 success, 2 bad input (the message says FILE:LINE:COL: what is wrong).");
  command->add_option("FILE", options->file, "bridge description (YAML)")->required();
  command->add_flag("--json", options->json, "print JSON instead of a table");
  command->add_flag("--pretty", options->pretty, "indent the JSON output");
  return [options]() {
    const auto bridge = bi::bridge::loadBridge(options->file);
    if (options->json) {
      fmt::print("{}\n", surfacesJson(bridge).dump(options->pretty ? 2 : -1));
    } else {
      printTable(bridge);
    }
    return static_cast<int>(bi::kExitSuccess);
  };
}

const bool registered = bi::cli::registerCommand({"surfaces", 10, &setupSurfaces});

}  // namespace
