#pragma once
// report.html: one self-contained page (inline SVG and CSS, no scripts, no external assets)
// with the summary, the plan, side and top views of the flown path over the bridge with the
// switch points (the paper's full-scale simulation figure), the correction velocities against
// the standoff and altitude targets over time (the paper's control figures) and the coverage
// of every surface.

#include <string>

#include "bridge/surfaces.hpp"
#include "mission/result.hpp"
#include "planning/plan.hpp"
#include "sim/as_built.hpp"

namespace bi::report {

struct ReportInputs {
  std::string bridge_path;
  std::string mission_path;  // empty: the defaults
  const bridge::Surfaces* surfaces = nullptr;
  const planning::Plan* plan = nullptr;
  const mission::MissionRun* run = nullptr;
  const sim::AsBuiltBridge* as_built = nullptr;  // none: the world was the description
};

std::string reportHtml(const ReportInputs& inputs);

}  // namespace bi::report
