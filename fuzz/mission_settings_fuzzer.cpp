// libFuzzer target: any text given as a mission file (`bridgeinspect simulate --mission`) must
// be read, as `simulate` reads it, into settings or a bi::InputError, never a crash, a hang,
// undefined behaviour or another exception. `simulate` reads the file four ways
// (mission/fly_bridge.cpp): the simulator's and the loop's sections, the planner's section, the
// clutter it adds to the world, and the autonomy's sections sized from the bridge; all four
// run here, the autonomy both with the paper's bridge and without one.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "bridge/load.hpp"
#include "core/input_error.hpp"
#include "mission/autonomy_setup.hpp"
#include "mission/settings.hpp"
#include "planning/mission_planning.hpp"
#include "sim/clutter.hpp"

namespace {

const bi::bridge::Model* paperModel() {
  static const bi::bridge::LoadedBridge bridge =
      bi::bridge::loadBridge(std::string(BI_SOURCE_DIR) + "/examples/paper-five-span.yaml");
  return bridge.model ? &*bridge.model : nullptr;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bi::bridge::Model* model = paperModel();  // loaded before the first input, not timed
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const bi::mission::MissionSettings settings =
        bi::mission::parseMissionSettings(text, "fuzz.yaml");
    bi::planning::PlannerOptions planner;
    bi::planning::applyMissionPlanningText(text, "fuzz.yaml", planner);
    bi::bridge::Solids solids;
    bi::sim::appendClutter(solids, settings.clutter);
    if (solids.mesh.tags.size() != solids.mesh.triangles.size()) std::abort();
    for (const auto& v : solids.mesh.vertices) {
      if (!v.allFinite()) std::abort();
    }
    (void)bi::mission::autonomySetup(settings, nullptr);
    (void)bi::mission::autonomySetup(settings, model);
  } catch (const bi::InputError&) {
    // Bad input, reported properly: what we want.
  }
  return 0;
}
