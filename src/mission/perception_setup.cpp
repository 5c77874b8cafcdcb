#include "mission/perception_setup.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bi::mission {
namespace {

using perception::SurfaceKind;

struct Span {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
};

double slack(double nominal, const PerceptionTolerance& t) {
  return std::max(t.min_m, t.fraction * nominal);
}

// The web as the vertical scan cuts it: from the soffit up to the deck's underside where the
// deck overhangs (the concave corner ends it), or to the deck top where the deck is flush
// with the web; measured along the web's slope.
Span webExtent(const bridge::Model& model) {
  const double flush_tolerance_m = 0.05;
  const bool flush = 0.5 * model.girder.deck_width_m <= model.webTopHalfWidth() + flush_tolerance_m;
  const double slope = std::cos(model.girder.web_inclination_rad);
  Span span;
  const double x0 = model.girderStartX();
  const double x1 = model.girderEndX();
  // Haunches vary smoothly between supports: 1 m stations bracket the extremes closely enough
  // for a tolerance of tens of centimetres (and at most a few thousand samples).
  const double step = std::max(1.0, (x1 - x0) / 4000.0);
  for (double x = x0;; x += step) {
    const double xs = std::min(x, x1);
    const double depth = model.girderDepth(xs) - (flush ? 0.0 : model.girder.deck_thickness_m);
    span.add(depth / slope);
    if (xs >= x1) break;
  }
  return span;
}

void setExtent(perception::SurfaceExpectation& e, const Span& span,
               const PerceptionTolerance& tolerance) {
  if (span.empty()) return;
  e.min_extent_m = std::max(0.0, span.lo - slack(span.lo, tolerance));
  e.max_extent_m = span.hi + slack(span.hi, tolerance);
}

}  // namespace

perception::PerceptionConfig perceptionConfigFor(const bridge::Model& model,
                                                 perception::PerceptionConfig base,
                                                 const PerceptionTolerance& tolerance) {
  // Columns: the side faces the drone looks at are the support's width along the bridge.
  Span columns;
  for (const bridge::Support& s : model.supports) {
    if (s.kind == bridge::SupportKind::Column) columns.add(s.width_m);
  }
  perception::SurfaceExpectation& column = base.expectation(SurfaceKind::kColumn);
  setExtent(column, columns, tolerance);
  if (!columns.empty()) {
    // The vertical scan's view of the column is its height, clipped by the region: only a
    // lower bound makes sense, and the narrowest column face is a fair one.
    column.secondary_min_extent_m = std::min(column.secondary_min_extent_m, columns.lo);
    // The girder entering the horizontal plane at a column top is recognised by a line
    // longer than any column is wide.
    base.cues.girder_min_length_m =
        std::max(base.cues.girder_min_length_m, 2.0 * columns.hi + slack(columns.hi, tolerance));
  }

  const Span web = webExtent(model);
  perception::SurfaceExpectation& girder = base.expectation(SurfaceKind::kGirder);
  setExtent(girder, web, tolerance);
  girder.max_extent_m += tolerance.girder_below_m;
  // The horizontal scan confirms the web along the bridge: a couple of metres always show.
  girder.secondary_min_extent_m = std::min(girder.secondary_min_extent_m, web.lo);

  // Soffit and deck: the region of interest may cut them, so the lower bound stays as generous
  // as perception's default; but no soffit or deck is wider than the bridge says. Without that
  // bound the ground past the bridge's end (a flat line below, as long as the region) passes
  // for the deck, and a top sweep follows the valley.
  Span soffit, deck;
  soffit.add(model.girder.bottom_width_m);
  for (const bridge::Support& s : model.supports) soffit.add(2.0 * model.bottomHalfWidth(s.x_m));
  deck.add(model.girder.deck_width_m);
  perception::SurfaceExpectation& bottom = base.expectation(SurfaceKind::kBottom);
  bottom.max_extent_m = soffit.hi + slack(soffit.hi, tolerance);
  bottom.min_extent_m = std::min(bottom.min_extent_m, 0.5 * soffit.lo);
  perception::SurfaceExpectation& top = base.expectation(SurfaceKind::kTop);
  top.max_extent_m = deck.hi + slack(deck.hi, tolerance);
  top.min_extent_m = std::min(top.min_extent_m, 0.5 * deck.lo);

  // "The deck below" / "the soffit above" is the slab at about its standoff: the valley floor
  // 13 m under a drone that has flown past the deck's end is not the deck.
  const double slab_standoff = std::max(model.inspection.standoff.of(bridge::SurfaceKind::Top),
                                        model.inspection.standoff.of(bridge::SurfaceKind::Bottom));
  base.cues.above_below_max_m =
      std::min(base.cues.above_below_max_m,
               slab_standoff + std::max(3.0, slack(slab_standoff, tolerance)));
  return base;
}

}  // namespace bi::mission
