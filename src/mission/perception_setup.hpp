#pragma once
// Perception's expectations of the bridge being flown (docs/missions.md, "Perception from the
// bridge"): perception's defaults describe the paper's section (2 m columns, a 3–5 m web); a
// real bridge has its own column widths and girder depth, and a surface whose size is outside
// the expected extent is not recognised at all. The bridge description knows those sizes, so
// the mission derives them, with a tolerance for noise, edge brackets and drift off the
// sweep line.

#include "bridge/model.hpp"
#include "perception/config.hpp"

namespace bi::mission {

struct PerceptionTolerance {
  double fraction = 0.2;  // of the nominal extent, either way
  double min_m = 0.6;     // but at least this (two rays apart at 12 m, plus an edge bracket)
  // A girder is also recognised from up to this far below its web (the web continued by a
  // flush column, its top edge seen): the drone arrives there from a column top, early when
  // the wind tilts its horizontal scan onto the web.
  double girder_below_m = 1.5;
};

// `base` with the column, girder, soffit and deck expectations and the girder cue sized for
// `model`. Kinds the model does not inspect keep sane values too (a transition may still see
// them).
perception::PerceptionConfig perceptionConfigFor(
    const bridge::Model& model,
    perception::PerceptionConfig base = perception::defaultPerceptionConfig(),
    const PerceptionTolerance& tolerance = {});

}  // namespace bi::mission
