// libFuzzer target: any text given to the bridge loader must produce a bridge or a
// bi::InputError, never a crash, a hang, undefined behaviour or another exception (an escaping
// exception aborts, which libFuzzer reports as a crash).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "bridge/load.hpp"
#include "core/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const bi::bridge::LoadedBridge bridge = bi::bridge::parseBridge(text, "fuzz.yaml");
    // What the loader returns must be usable: finite nodes, real polygons, sane meshes.
    for (const auto& surface : bridge.surfaces.surfaces) {
      if (!surface.nodes[0].position.allFinite() || !surface.nodes[1].position.allFinite() ||
          surface.polygon.vertices.size() < 3 || !surface.outward_normal.allFinite()) {
        std::abort();
      }
    }
    if (bridge.solids) {
      const auto& mesh = bridge.solids->mesh;
      if (mesh.tags.size() != mesh.triangles.size()) std::abort();
      for (const auto& v : mesh.vertices) {
        if (!v.allFinite()) std::abort();
      }
    }
  } catch (const bi::InputError&) {
    // Bad input, reported properly: what we want.
  }
  return 0;
}
