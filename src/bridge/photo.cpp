#include "bridge/photo.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "bridge/read_common.hpp"
#include "bridge/surface_ids.hpp"

namespace bi::bridge {
namespace {

using geometry::Vec2;
using geometry::Vec3;
using yaml::MapReader;
using yaml::Range;

constexpr std::size_t kMaxOutlines = 2 * ModelLimits::kMaxSupports;
constexpr std::size_t kMaxVertices = 1000;
constexpr double kMaxPixel = 1e6;
const Range kPixel = Range::magnitude(kMaxPixel);

Vec2 readPixel(const yaml::SequenceReader& pair) {
  return Vec2(pair.number(0, kPixel, "px"), pair.number(1, kPixel, "px"));
}

Vec2 readPixelField(const MapReader& block, std::string_view key) {
  if (!block.has(key)) block.fail(key, "is missing: give it as [u, v] in pixels");
  const YAML::Node node = block.node(key);
  if (!node.IsSequence() || node.size() != 2) block.fail(key, "must be [u, v] in pixels");
  return readPixel(yaml::SequenceReader(node, block.file(), block.fieldPath(key)));
}

// Upper boundary of a polygon (world x–z) at station x: the highest crossing of the vertical
// line, or nothing when x is outside the polygon's x-range.
std::optional<double> topAt(const std::vector<Vec2>& ring, double x) {
  std::optional<double> top;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2& a = ring[i];
    const Vec2& b = ring[(i + 1) % ring.size()];
    const double lo = std::min(a.x(), b.x());
    const double hi = std::max(a.x(), b.x());
    if (x < lo || x > hi) continue;
    double z = std::max(a.y(), b.y());
    if (hi > lo) z = a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x());
    top = top ? std::max(*top, z) : z;
  }
  return top;
}

struct WorldOutline {
  SurfaceKind kind = SurfaceKind::Girder;
  std::vector<Vec2> ring;  // (x, z)
  double x_min = 0.0;
  double x_max = 0.0;
  double z_min = 0.0;
  double z_max = 0.0;
};

}  // namespace

Vec2 PhotoDescription::toWorld(const Vec2& pixel) const {
  const double du = pixel.x() - origin_px.x();
  const double x = (face == Face::Left ? -du : du) * m_per_px;
  return Vec2(x, datum_z_m + (origin_px.y() - pixel.y()) * m_per_px);
}

PhotoDescription readPhoto(const MapReader& root) {
  root.allowKeys({"format", "name", "description", "photo", "surfaces", "inspect", "launch"});
  PhotoDescription photo;
  photo.name = root.string("name", fileStem(root.file()));
  const MapReader block = root.map("photo");
  block.allowKeys({"image", "width_px", "height_px", "face", "origin_px", "datum_z_m",
                   "face_y_m", "m_per_px", "known_length"});
  block.string("image", "");
  const std::optional<double> width = block.optionalNumber("width_px", Range::positive(kMaxPixel));
  const std::optional<double> height = block.optionalNumber("height_px", Range::positive(kMaxPixel));
  photo.face = block.choice("face", "right", {"right", "left"}) == "left" ? Face::Left : Face::Right;
  photo.origin_px = readPixelField(block, "origin_px");
  photo.datum_z_m = block.number("datum_z_m", 0.0, Range::magnitude(ModelLimits::kMaxElevation_m));
  photo.face_y_m = block.number("face_y_m", 0.0, Range::magnitude(ModelLimits::kMaxCoordinate_m));
  const bool direct = block.has("m_per_px");
  const bool known = block.has("known_length");
  if (direct == known) {
    block.failHere(direct ? "gives both m_per_px and known_length: give one"
                          : "needs a scale: m_per_px, or known_length {from_px, to_px, length_m}");
  }
  if (direct) {
    photo.m_per_px = block.number("m_per_px", Range::positive(100.0));
  } else {
    const MapReader length = block.map("known_length");
    length.allowKeys({"from_px", "to_px", "length_m"});
    const Vec2 from = readPixelField(length, "from_px");
    const Vec2 to = readPixelField(length, "to_px");
    const double metres = length.number("length_m", Range::positive(ModelLimits::kMaxCoordinate_m));
    const double pixels = (to - from).norm();
    if (pixels < 10.0) {
      length.fail("to_px", "is only " + yaml::formatNumber(pixels) +
                               " px from from_px: a known length needs points at least 10 px apart");
    }
    photo.m_per_px = metres / pixels;
  }

  photo.inspection = readInspection(root, false);
  const auto inspect = root.optionalMap("inspect");
  if (inspect && inspect->has("faces") &&
      (photo.inspection.left != (photo.face == Face::Left) ||
       photo.inspection.right != (photo.face == Face::Right))) {
    inspect->fail("faces", std::string("must be just the photo's face (photo.face: ") +
                               (photo.face == Face::Left ? "left" : "right") +
                               "): a photo shows one side face");
  }
  photo.inspection.left = photo.face == Face::Left;
  photo.inspection.right = photo.face == Face::Right;
  photo.launch = readLaunch(root);

  const auto list = root.sequence("surfaces", 1, kMaxOutlines);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const MapReader entry = list.map(i);
    entry.allowKeys({"kind", "polygon_px", "name"});
    PhotoOutline outline;
    outline.where = entry.location();
    outline.kind = entry.choice("kind", {"girder", "column"}) == "column" ? SurfaceKind::Column
                                                                          : SurfaceKind::Girder;
    const auto points = entry.sequence("polygon_px", 3, kMaxVertices);
    for (std::size_t p = 0; p < points.size(); ++p) {
      const Vec2 pixel = readPixel(points.sequence(p, 2, 2));
      if ((width && (pixel.x() < 0.0 || pixel.x() > *width)) ||
          (height && (pixel.y() < 0.0 || pixel.y() > *height))) {
        points.fail(p, "= [" + yaml::formatNumber(pixel.x()) + ", " + yaml::formatNumber(pixel.y()) +
                           "] lies outside the " + yaml::formatNumber(width.value_or(0)) + " x " +
                           yaml::formatNumber(height.value_or(0)) + " px photo");
      }
      outline.pixels.vertices.push_back(pixel);
    }
    const auto& corners = outline.pixels.vertices;
    for (std::size_t a = 0; a < corners.size(); ++a) {
      for (std::size_t b = a + 1; b < corners.size(); ++b) {
        if (corners[a] == corners[b]) {
          entry.fail("polygon_px", "is not a simple polygon: corner " + std::to_string(b) +
                                       " repeats corner " + std::to_string(a));
        }
      }
    }
    if (const auto crossing = outline.pixels.firstSelfIntersection()) {
      entry.fail("polygon_px", "is not a simple polygon: edge " + std::to_string(crossing->first) +
                                   " crosses edge " + std::to_string(crossing->second) +
                                   " (list the corners in order around the outline)");
    }
    if (!outline.pixels.isSimple()) {
      entry.fail("polygon_px", "is not a simple polygon (repeated corner or fewer than 3)");
    }
    if (outline.pixels.area() < 1.0) entry.fail("polygon_px", "has (almost) no area");
    photo.outlines.push_back(std::move(outline));
  }
  return photo;
}

Surfaces buildSurfaces(const PhotoDescription& photo) {
  Surfaces out;
  out.from_model = false;
  std::vector<WorldOutline> outlines;
  for (const auto& outline : photo.outlines) {
    WorldOutline world;
    world.kind = outline.kind;
    for (const auto& pixel : outline.pixels.vertices) world.ring.push_back(photo.toWorld(pixel));
    world.x_min = world.x_max = world.ring.front().x();
    world.z_min = world.z_max = world.ring.front().y();
    for (const auto& p : world.ring) {
      world.x_min = std::min(world.x_min, p.x());
      world.x_max = std::max(world.x_max, p.x());
      world.z_min = std::min(world.z_min, p.y());
      world.z_max = std::max(world.z_max, p.y());
    }
    outlines.push_back(std::move(world));
  }
  // Position along the bridge: by the middle of each outline's x-range.
  std::vector<std::size_t> order(outlines.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return outlines[a].x_min + outlines[a].x_max < outlines[b].x_min + outlines[b].x_max;
  });

  const double sign = photo.face == Face::Left ? 1.0 : -1.0;
  const Inspection& inspection = photo.inspection;
  // The girder's top edge over station x: the girder outline above it (or the nearest one).
  auto girderTop = [&](double x, double fallback) {
    std::optional<double> best;
    double best_gap = std::numeric_limits<double>::max();
    for (const auto& g : outlines) {
      if (g.kind != SurfaceKind::Girder) continue;
      const double gap = x < g.x_min ? g.x_min - x : (x > g.x_max ? x - g.x_max : 0.0);
      if (gap < best_gap) {
        best_gap = gap;
        best = topAt(g.ring, std::clamp(x, g.x_min, g.x_max));
      }
    }
    return best.value_or(fallback);
  };
  // A girder end over a column sits at the column's centre line, as the model's nodes do.
  auto nodeStation = [&](double x_end) {
    for (const auto& c : outlines) {
      if (c.kind == SurfaceKind::Column && x_end >= c.x_min - 1e-6 && x_end <= c.x_max + 1e-6) {
        return 0.5 * (c.x_min + c.x_max);
      }
    }
    return x_end;
  };

  for (std::size_t rank = 0; rank < order.size(); ++rank) {
    const WorldOutline& outline = outlines[order[rank]];
    Surface surface;
    surface.id = surfaceId(photo.face, positionLetters(rank));
    surface.kind = outline.kind;
    surface.face = photo.face;
    surface.index_along_bridge = static_cast<int>(rank);
    surface.standoff_m = inspection.standoff.of(outline.kind);
    surface.outward_normal = Vec3(0.0, sign, 0.0);
    for (const auto& p : outline.ring) surface.polygon.vertices.emplace_back(p.x(), photo.face_y_m, p.y());
    orientOutward(surface.polygon, surface.outward_normal);
    const double y_node = photo.face_y_m + sign * surface.standoff_m;
    if (outline.kind == SurfaceKind::Column) {
      const double x = 0.5 * (outline.x_min + outline.x_max);
      const double z_top = girderTop(x, outline.z_max + inspection.sweep_below_top_m);
      surface.nodes = {Node{0, Vec3(x, y_node, outline.z_min + inspection.column_foot_clearance_m)},
                       Node{0, Vec3(x, y_node, z_top - inspection.sweep_below_top_m)}};
      surface.routines = {Routine::CU, Routine::CD};
    } else {
      auto node = [&](double x_end) {
        const double x = nodeStation(x_end);
        const double top = topAt(outline.ring, std::clamp(x, outline.x_min, outline.x_max))
                               .value_or(outline.z_max);
        return Node{0, Vec3(x, y_node, top - inspection.sweep_below_top_m)};
      };
      surface.nodes = {node(outline.x_min), node(outline.x_max)};
      surface.sweep_below_top_m = inspection.sweep_below_top_m;
      surface.routines = photo.face == Face::Right ? std::array{Routine::GR, Routine::GL}
                                                   : std::array{Routine::GL, Routine::GR};
    }
    out.surfaces.push_back(std::move(surface));
  }
  numberNodes(out);
  return out;
}

}  // namespace bi::bridge
