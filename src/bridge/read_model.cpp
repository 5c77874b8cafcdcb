#include "bridge/read_model.hpp"

#include <algorithm>
#include <cmath>

#include "bridge/read_common.hpp"

namespace bi::bridge {
namespace {

using yaml::formatNumber;
using yaml::MapReader;
using yaml::Range;

const Range kCoordinate = Range::magnitude(ModelLimits::kMaxCoordinate_m);
const Range kElevation = Range::magnitude(ModelLimits::kMaxElevation_m);
const Range kDimension = Range::positive(ModelLimits::kMaxDimension_m);

std::string metres(double value) { return formatNumber(value) + " m"; }

[[noreturn]] void failAt(const SourceLocation& where, const std::string& message) {
  throw InputError(where, message);
}

std::vector<Support> readSupports(const MapReader& root, bool have_terrain) {
  const auto list = root.sequence("supports", 2, ModelLimits::kMaxSupports);
  std::vector<Support> supports;
  supports.reserve(list.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    const MapReader entry = list.map(i);
    entry.allowKeys({"kind", "x_m", "width_m", "depth_m", "ground_z_m", "name"});
    Support support;
    support.where = entry.location();
    support.kind = entry.choice("kind", "column", {"column", "abutment"}) == "abutment"
                       ? SupportKind::Abutment
                       : SupportKind::Column;
    support.x_m = entry.number("x_m", kCoordinate);
    support.width_m = entry.number("width_m", kDimension);
    support.depth_m = entry.number("depth_m", kDimension);
    if (entry.has("ground_z_m")) {
      support.ground_z_m = entry.number("ground_z_m", kElevation);
    } else if (!have_terrain) {
      entry.failHere("needs ground_z_m (the ground elevation at its foot) when the file has no "
                     "terrain");
    } else {
      support.ground_z_m = std::nan("");  // filled from the terrain below
    }
    if (i > 0) {
      const Support& previous = supports.back();
      if (!(support.x_m > previous.x_m)) {
        entry.fail("x_m", "= " + metres(support.x_m) + " is not greater than " + list.fieldPath(i - 1) +
                              ".x_m = " + metres(previous.x_m) +
                              ": list supports in increasing x");
      }
      const double gap = (support.x_m - 0.5 * support.width_m) -
                         (previous.x_m + 0.5 * previous.width_m);
      if (gap < 0.0) {
        entry.failHere("(x " + metres(support.x_m - 0.5 * support.width_m) + " to " +
                       metres(support.x_m + 0.5 * support.width_m) + ") overlaps " +
                       list.fieldPath(i - 1) + " (x " +
                       metres(previous.x_m - 0.5 * previous.width_m) + " to " +
                       metres(previous.x_m + 0.5 * previous.width_m) + ") by " + metres(-gap));
      }
    }
    supports.push_back(support);
  }
  return supports;
}

void checkSpans(const MapReader& root, const std::vector<Support>& supports) {
  if (!root.has("spans_m")) return;
  const auto list = root.sequence("spans_m", 1, ModelLimits::kMaxSupports);
  const std::size_t expected = supports.size() - 1;
  if (list.size() != expected) {
    root.fail("spans_m", "lists " + std::to_string(list.size()) + " spans but the " +
                             std::to_string(supports.size()) + " supports make " +
                             std::to_string(expected));
  }
  constexpr double kTolerance_m = 0.01;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const double span = list.number(i, kDimension, "m");
    const double between = supports[i + 1].x_m - supports[i].x_m;
    if (std::abs(span - between) > kTolerance_m) {
      list.fail(i, "= " + metres(span) + " does not match supports[" + std::to_string(i) +
                       "] to supports[" + std::to_string(i + 1) + "] (x " +
                       metres(supports[i].x_m) + " to " + metres(supports[i + 1].x_m) + " = " +
                       metres(between) + ")");
    }
  }
}

Girder readGirder(const MapReader& root, std::size_t support_count) {
  const MapReader block = root.map("girder");
  block.allowKeys({"depth_m", "depth_at_supports_m", "mid_span_depth_m", "haunch",
                   "bottom_width_m", "web_inclination_deg", "deck_width_m", "deck_thickness_m"});
  Girder girder;
  const bool constant = block.has("depth_m");
  const bool per_support = block.has("depth_at_supports_m");
  if (constant == per_support) {
    block.failHere(constant ? "gives both depth_m and depth_at_supports_m: give one"
                            : "needs depth_m (constant depth) or depth_at_supports_m (one per "
                              "support)");
  }
  if (constant) {
    girder.depth_at_supports_m.assign(support_count, block.number("depth_m", kDimension));
  } else {
    girder.depth_at_supports_m =
        block.numbers("depth_at_supports_m", 1, ModelLimits::kMaxSupports, kDimension);
    if (girder.depth_at_supports_m.size() != support_count) {
      block.fail("depth_at_supports_m", "lists " +
                                            std::to_string(girder.depth_at_supports_m.size()) +
                                            " depths for " + std::to_string(support_count) +
                                            " supports: give one per support");
    }
  }
  girder.mid_span_depth_m = block.optionalNumber("mid_span_depth_m", kDimension);
  girder.haunch = block.choice("haunch", "linear", {"linear", "parabolic"}) == "parabolic"
                      ? Haunch::Parabolic
                      : Haunch::Linear;
  girder.bottom_width_m = block.number("bottom_width_m", kDimension);
  girder.web_inclination_rad = geometry::degToRad(
      block.number("web_inclination_deg", 0.0, Range{0.0, 45.0, false}));
  girder.deck_thickness_m = block.number("deck_thickness_m", 0.25, kDimension);

  const double min_depth =
      std::min(*std::min_element(girder.depth_at_supports_m.begin(), girder.depth_at_supports_m.end()),
               girder.mid_span_depth_m.value_or(std::numeric_limits<double>::max()));
  const double max_depth =
      std::max(*std::max_element(girder.depth_at_supports_m.begin(), girder.depth_at_supports_m.end()),
               girder.mid_span_depth_m.value_or(0.0));
  if (girder.deck_thickness_m >= min_depth) {
    block.fail("deck_thickness_m", "= " + metres(girder.deck_thickness_m) +
                                       " is not less than the girder's smallest depth (" +
                                       metres(min_depth) + ")");
  }
  const double tan_theta = std::tan(girder.web_inclination_rad);
  const double top_width = girder.bottom_width_m + 2.0 * (min_depth - girder.deck_thickness_m) * tan_theta;
  const double deepest_bottom = top_width - 2.0 * (max_depth - girder.deck_thickness_m) * tan_theta;
  if (deepest_bottom < 0.1) {
    block.fail("web_inclination_deg",
               "makes the soffit vanish where the girder is deepest (" + metres(max_depth) +
                   "): the webs would meet " + (deepest_bottom < 0 ? "above" : "at") +
                   " the bottom; use a smaller inclination or a wider bottom_width_m");
  }
  girder.deck_width_m = block.number("deck_width_m", top_width, kDimension);
  if (girder.deck_width_m < top_width - 1e-9) {
    block.fail("deck_width_m", "= " + metres(girder.deck_width_m) +
                                   " is narrower than the top of the box (" + metres(top_width) +
                                   " from bottom_width_m and web_inclination_deg)");
  }
  return girder;
}

Profile readProfile(const MapReader& root) {
  const MapReader block = root.map("profile");
  block.allowKeys({"start_z_m", "grade_pct", "vertical_curve"});
  const Range grade_range = Range::magnitude(15.0);
  Profile profile;
  profile.start_z_m = block.number("start_z_m", kElevation);
  profile.grade = block.number("grade_pct", 0.0, grade_range) / 100.0;
  if (const auto curve = block.optionalMap("vertical_curve")) {
    curve->allowKeys({"start_x_m", "length_m", "end_grade_pct"});
    VerticalCurve vc;
    vc.start_x_m = curve->number("start_x_m", kCoordinate);
    vc.length_m = curve->number("length_m", Range::positive(ModelLimits::kMaxCoordinate_m));
    vc.end_grade = curve->number("end_grade_pct", grade_range) / 100.0;
    profile.curve = vc;
  }
  return profile;
}

std::vector<TerrainPoint> readTerrain(const MapReader& root) {
  std::vector<TerrainPoint> terrain;
  const auto list = root.optionalSequence("terrain", 1, ModelLimits::kMaxTerrainPoints);
  if (!list) return terrain;
  terrain.reserve(list->size());
  for (std::size_t i = 0; i < list->size(); ++i) {
    const MapReader point = list->map(i);
    point.allowKeys({"x_m", "z_m"});
    TerrainPoint p{point.number("x_m", kCoordinate), point.number("z_m", kElevation)};
    if (!terrain.empty() && !(p.x_m > terrain.back().x_m)) {
      point.fail("x_m", "= " + metres(p.x_m) + " is not greater than the previous point's " +
                            metres(terrain.back().x_m) + ": list terrain points in increasing x");
    }
    terrain.push_back(p);
  }
  return terrain;
}

// Checks that need the whole model: the girder clears the ground, the sweeps make sense.
void checkGeometry(const MapReader& root, const Model& model) {
  const auto supports = root.sequence("supports", 2, ModelLimits::kMaxSupports);
  for (std::size_t i = 0; i < model.supports.size(); ++i) {
    const Support& s = model.supports[i];
    const double soffit = model.girderBottomZ(s.x_m);
    if (soffit - s.ground_z_m < 0.5) {
      failAt(s.where, supports.fieldPath(i) + " at x " + metres(s.x_m) + ": the soffit (z " +
                          metres(soffit) + ") is not at least 0.5 m above the ground (z " +
                          metres(s.ground_z_m) + ")");
    }
  }
  if (!model.terrain.empty()) {
    const auto terrain = root.sequence("terrain", 1, ModelLimits::kMaxTerrainPoints);
    for (std::size_t i = 0; i < model.terrain.size(); ++i) {
      const double x = model.terrain[i].x_m;
      if (x < model.girderStartX() || x > model.girderEndX()) continue;
      if (model.terrain[i].z_m >= model.girderBottomZ(x)) {
        terrain.fail(i, "at x " + metres(x) + " (z " + metres(model.terrain[i].z_m) +
                            ") reaches the soffit (z " + metres(model.girderBottomZ(x)) + ")");
      }
    }
  }
  double min_depth = std::numeric_limits<double>::max();
  for (const double d : model.girder.depth_at_supports_m) min_depth = std::min(min_depth, d);
  if (model.girder.mid_span_depth_m) min_depth = std::min(min_depth, *model.girder.mid_span_depth_m);
  if ((model.inspection.left || model.inspection.right) &&
      model.inspection.sweep_below_top_m >= min_depth) {
    const std::string problem = " puts the side sweep at or below the soffit where the girder "
                                "is shallowest (depth " + metres(min_depth) + ")";
    const auto inspect = root.optionalMap("inspect");
    if (inspect && inspect->has("sweep_below_top_m")) {
      inspect->fail("sweep_below_top_m", "= " + metres(model.inspection.sweep_below_top_m) + problem);
    }
    root.failHere("the default inspect.sweep_below_top_m (" +
                  metres(model.inspection.sweep_below_top_m) + ")" + problem +
                  "; set a smaller one");
  }
}

// A slab split into more lanes than the planner should be asked to order.
void checkSlabLanes(const MapReader& root, const Model& model) {
  for (const Face face : {Face::Bottom, Face::Top}) {
    if (!model.inspection.inspects(face)) continue;
    for (std::size_t span = 0; span < model.spanCount(); ++span) {
      const int lanes = slabLaneCount(model, span, face);
      if (lanes <= ModelLimits::kMaxSlabLanes) continue;
      const std::string slab = std::string(face == Face::Bottom ? "soffit" : "deck top") +
                               " of span " + std::to_string(span + 1) + " (supports[" +
                               std::to_string(span) + "] to supports[" +
                               std::to_string(span + 1) + "])";
      const std::string limit =
          "; the limit is " + std::to_string(ModelLimits::kMaxSlabLanes) + " per span";
      const auto inspect = root.optionalMap("inspect");
      if (inspect && inspect->has("slab_lane_width_m")) {
        inspect->fail("slab_lane_width_m", "= " + metres(model.inspection.slab_lane_width_m) +
                                               " splits the " + slab + " into " +
                                               std::to_string(lanes) + " lanes" + limit +
                                               ": use wider lanes");
      }
      // The default lane width: the slab's own width is what asks for the lanes.
      const MapReader girder = root.map("girder");
      const char* width_key = face == Face::Bottom ? "bottom_width_m" : "deck_width_m";
      const std::string problem = "splits the " + slab + " into " + std::to_string(lanes) +
                                  " lanes of the default inspect.slab_lane_width_m (" +
                                  metres(model.inspection.slab_lane_width_m) + ")" + limit +
                                  ": set a wider inspect.slab_lane_width_m";
      if (girder.has(width_key)) {
        girder.fail(width_key, "= " + metres(girder.number(width_key, kDimension)) + " " + problem);
      }
      girder.failHere("(its box's top width) " + problem);
    }
  }
}

}  // namespace

void checkNodesClear(const Model& model, const Surfaces& surfaces, const MapReader& root) {
  const auto inspect = root.optionalMap("inspect");
  const SourceLocation where = inspect ? inspect->location() : root.location();
  for (const auto& surface : surfaces.surfaces) {
    for (const auto& node : surface.nodes) {
      const geometry::Vec3& p = node.position;
      const std::string name = "surface " + surface.id + ": node " + std::to_string(node.id) +
                               " at (" + formatNumber(p.x()) + ", " + formatNumber(p.y()) + ", " +
                               formatNumber(p.z()) + ") m";
      const double ground = model.groundZ(p.x());
      if (p.z() < ground + 0.5) {
        failAt(where, name + " is not at least 0.5 m above the ground (z " + metres(ground) +
                          "): raise the bridge, lower the terrain or reduce the standoff");
      }
      for (std::size_t i = 0; i < model.supports.size(); ++i) {
        // Just over a support's top is no place to fly either: a pier head deeper than the
        // girder is wide stands under the side sweep there.
        constexpr double kOverTop_m = 1.0;
        geometry::Aabb box = model.columnBox(i);
        box.max.z() += kOverTop_m;
        if (box.contains(p)) {
          failAt(model.supports[i].where,
                 name + " is inside supports[" + std::to_string(i) + "] or less than 1 m above it, "
                     "where no drone can fly: the support is too wide or deep (or too close "
                     "to another) for this standoff");
        }
      }
    }
  }
}

Model readModel(const MapReader& root) {
  root.allowKeys({"format", "name", "description", "supports", "spans_m", "girder", "profile",
                  "terrain", "inspect", "launch"});
  Model model;
  model.name = root.string("name", fileStem(root.file()));
  model.terrain = readTerrain(root);
  model.supports = readSupports(root, !model.terrain.empty());
  for (auto& support : model.supports) {
    if (std::isnan(support.ground_z_m)) support.ground_z_m = model.groundZ(support.x_m);
  }
  checkSpans(root, model.supports);
  model.girder = readGirder(root, model.supports.size());
  model.profile = readProfile(root);
  model.inspection = readInspection(root, true);
  model.launch = readLaunch(root);
  checkGeometry(root, model);
  checkSlabLanes(root, model);
  return model;
}

}  // namespace bi::bridge
