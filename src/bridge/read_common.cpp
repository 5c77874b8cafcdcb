#include "bridge/read_common.hpp"

#include <algorithm>
#include <filesystem>

namespace bi::bridge {

Inspection readInspection(const yaml::MapReader& root, bool allow_horizontal) {
  Inspection inspection;
  const auto block = root.optionalMap("inspect");
  if (!block) return inspection;
  block->allowKeys({"faces", "standoff_m", "sweep_below_top_m", "column_foot_clearance_m",
                    "slab_lane_width_m"});
  const auto standoff_range = yaml::Range::positive(ModelLimits::kMaxStandoff_m);
  if (const auto faces = block->optionalSequence("faces", 1, 4)) {
    inspection.right = false;
    std::vector<Face> seen;
    for (std::size_t i = 0; i < faces->size(); ++i) {
      const YAML::Node item = faces->node(i);
      const std::string text = item.IsScalar() ? item.Scalar() : std::string();
      const auto face = faceFromString(text);
      if (!face) {
        std::string message = "must be one of left, right, bottom, top";
        if (const auto guess = yaml::nearestKey(text, {"left", "right", "bottom", "top"})) {
          message += "; did you mean '" + *guess + "'?";
        }
        faces->fail(i, message);
      }
      if (!allow_horizontal && (*face == Face::Bottom || *face == Face::Top)) {
        faces->fail(i, "'" + text + "' cannot be inspected from a side-view photo: use left or right");
      }
      if (std::find(seen.begin(), seen.end(), *face) != seen.end()) {
        faces->fail(i, "lists face '" + text + "' twice");
      }
      seen.push_back(*face);
      switch (*face) {
        case Face::Left: inspection.left = true; break;
        case Face::Right: inspection.right = true; break;
        case Face::Bottom: inspection.bottom = true; break;
        case Face::Top: inspection.top = true; break;
      }
    }
  }
  if (block->has("standoff_m")) {
    if (block->node("standoff_m").IsMap()) {
      const auto per_kind = block->map("standoff_m");
      per_kind.allowKeys({"girder", "column", "bottom", "top"});
      Standoffs& s = inspection.standoff;
      s.girder_m = per_kind.number("girder", s.girder_m, standoff_range);
      s.column_m = per_kind.number("column", s.column_m, standoff_range);
      s.bottom_m = per_kind.number("bottom", s.bottom_m, standoff_range);
      s.top_m = per_kind.number("top", s.top_m, standoff_range);
    } else {
      const double all = block->number("standoff_m", standoff_range);
      inspection.standoff = {all, all, all, all};
    }
  }
  inspection.sweep_below_top_m = block->number("sweep_below_top_m", inspection.sweep_below_top_m,
                                               yaml::Range::nonNegative(ModelLimits::kMaxDimension_m));
  inspection.column_foot_clearance_m =
      block->number("column_foot_clearance_m", inspection.column_foot_clearance_m,
                    yaml::Range::nonNegative(ModelLimits::kMaxDimension_m));
  if (block->has("slab_lane_width_m") && !allow_horizontal) {
    block->fail("slab_lane_width_m", "has no effect in the photo form, which has no soffit or "
                                     "deck surfaces: remove it");
  }
  inspection.slab_lane_width_m =
      block->number("slab_lane_width_m", inspection.slab_lane_width_m,
                    yaml::Range{0.5, ModelLimits::kMaxDimension_m, true});
  return inspection;
}

std::optional<geometry::Vec3> readLaunch(const yaml::MapReader& root) {
  const auto block = root.optionalMap("launch");
  if (!block) return std::nullopt;
  block->allowKeys({"x_m", "y_m", "z_m"});
  const auto horizontal = yaml::Range::magnitude(ModelLimits::kMaxCoordinate_m);
  return geometry::Vec3(block->number("x_m", horizontal), block->number("y_m", horizontal),
                        block->number("z_m", yaml::Range::magnitude(ModelLimits::kMaxElevation_m)));
}

std::string fileStem(const std::string& path) {
  const std::string stem = std::filesystem::path(path).stem().string();
  return stem.empty() ? std::string("bridge") : stem;
}

}  // namespace bi::bridge
