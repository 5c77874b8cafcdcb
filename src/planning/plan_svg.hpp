#pragma once
// A picture of a plan a user checks at a glance, in the spirit of the paper's figures: the
// surfaces (red outlines and letters), their nodes (green, numbered), and the tour (inspect legs
// solid and numbered in order, transits dashed, hops dotted), launch black, landing red.
// Side view (x along the bridge, z up); a plan over more than one side face also gets a top
// view (x, y).

#include <string>

#include "bridge/surfaces.hpp"
#include "planning/plan.hpp"

namespace bi::planning {

std::string planSvg(const bridge::Surfaces& surfaces, const Plan& plan);

}  // namespace bi::planning
