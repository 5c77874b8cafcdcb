#include "localization/structure_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>
#include <stdexcept>

#include "geometry/distance.hpp"

namespace bi::localization {
namespace {

using geometry::Vec3;

// Coarser than the precision of a face's normal test: a closest point this near the plane's
// foot is inside the face.
constexpr double kOnFaceTolerance_m = 1e-6;
// A ray this close to parallel with a face (|cos| of its angle to the normal, ≈ 85°) does not
// return from it: a horizontal scan taken just above the ground is not the ground.
constexpr double kMinIncidence = 0.087;

}  // namespace

StructureMap StructureMap::fromSolids(const bridge::Solids& solids, const MapGridConfig& config) {
  std::vector<bool> terrain(solids.parts.size(), false);
  for (std::size_t i = 0; i < solids.parts.size(); ++i)
    terrain[i] = solids.parts[i].kind == bridge::SolidKind::Terrain;
  return StructureMap(solids.mesh, std::move(terrain), config);
}

StructureMap::StructureMap(const geometry::TriangleMesh& mesh, std::vector<bool> terrain_tags,
                           const MapGridConfig& config)
    : config_(config) {
  if (!(config.cell_m > 0.0) || !(config.band_m > 0.0) || !(config.reach_m >= 0.0))
    throw std::invalid_argument("map grid: cell_m and band_m must be > 0 and reach_m >= 0");
  geometry::Aabb structure;
  geometry::Aabb everything;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const geometry::Triangle& t = mesh.triangles[i];
    Face f{mesh.vertices[t.a], mesh.vertices[t.b], mesh.vertices[t.c], Vec3::UnitZ(), false};
    if (!f.a.allFinite() || !f.b.allFinite() || !f.c.allFinite())
      throw std::invalid_argument("map: triangle " + std::to_string(i) + " has a non-finite vertex");
    const Vec3 n = (f.b - f.a).cross(f.c - f.a);
    if (n.norm() < 1e-12) continue;  // degenerate: no face to match against
    f.normal = n.normalized();
    const std::uint32_t tag = i < mesh.tags.size() ? mesh.tags[i] : 0;
    f.terrain = tag < terrain_tags.size() && terrain_tags[tag];
    for (const Vec3* v : {&f.a, &f.b, &f.c}) {
      everything.extend(*v);
      if (!f.terrain) structure.extend(*v);
    }
    faces_.push_back(f);
  }
  dropHiddenFaces();
  if (faces_.empty()) return;
  if (structure.min.x() > structure.max.x()) structure = everything;  // terrain only
  // The structure's neighbourhood: what a LiDAR can see from anywhere it still sees the bridge.
  grid_bounds_.min = structure.min - Vec3(config.reach_m, config.reach_m, config.band_m);
  grid_bounds_.max = structure.max + Vec3::Constant(config.reach_m);
  grid_bounds_.min.z() = std::max(grid_bounds_.min.z(), everything.min.z() - config.band_m);
  const Vec3 extent = grid_bounds_.extent() / config.cell_m;
  for (int axis = 0; axis < 3; ++axis)
    dims_[axis] = std::max(1, static_cast<int>(std::ceil(extent[axis])));
  const std::size_t cell_count =
      static_cast<std::size_t>(dims_.x()) * static_cast<std::size_t>(dims_.y()) *
      static_cast<std::size_t>(dims_.z());

  // Two passes over the same cells (count, then fill): one flat array, no per-cell vectors.
  const double reach = config.band_m + 0.5 * std::sqrt(3.0) * config.cell_m;
  auto forEachCell = [&](const Face& f, auto&& visit) {
    Vec3 lo = f.a.cwiseMin(f.b).cwiseMin(f.c) - Vec3::Constant(reach);
    Vec3 hi = f.a.cwiseMax(f.b).cwiseMax(f.c) + Vec3::Constant(reach);
    Eigen::Vector3i c0, c1;
    for (int axis = 0; axis < 3; ++axis) {
      c0[axis] = std::clamp(
          static_cast<int>(std::floor((lo[axis] - grid_bounds_.min[axis]) / config.cell_m)), 0,
          dims_[axis] - 1);
      c1[axis] = std::clamp(
          static_cast<int>(std::floor((hi[axis] - grid_bounds_.min[axis]) / config.cell_m)), 0,
          dims_[axis] - 1);
    }
    for (int z = c0.z(); z <= c1.z(); ++z)
      for (int y = c0.y(); y <= c1.y(); ++y)
        for (int x = c0.x(); x <= c1.x(); ++x) {
          const Vec3 centre =
              grid_bounds_.min + config.cell_m * Vec3(x + 0.5, y + 0.5, z + 0.5);
          if (geometry::distanceToTriangle(centre, f.a, f.b, f.c) > reach) continue;
          visit((static_cast<std::size_t>(z) * static_cast<std::size_t>(dims_.y()) +
                 static_cast<std::size_t>(y)) * static_cast<std::size_t>(dims_.x()) +
                static_cast<std::size_t>(x));
        }
  };
  cell_begin_.assign(cell_count + 1, 0);
  for (const Face& f : faces_) forEachCell(f, [&](std::size_t cell) { ++cell_begin_[cell + 1]; });
  for (std::size_t i = 0; i < cell_count; ++i) cell_begin_[i + 1] += cell_begin_[i];
  cell_faces_.resize(cell_begin_.back());
  std::vector<std::uint32_t> fill(cell_begin_.begin(), cell_begin_.end() - 1);
  for (std::size_t i = 0; i < faces_.size(); ++i)
    forEachCell(faces_[i], [&](std::size_t cell) {
      cell_faces_[fill[cell]++] = static_cast<std::uint32_t>(i);
    });
}

// Where two solids meet face to face (the caps between girder segments at every station, a
// deck slab on its girder) both faces are inside the structure and no LiDAR can see them;
// matching a scan point to one would pull it inside. They come in pairs: coplanar, facing
// each other, overlapping. Faces are bucketed by their plane so that only faces of the same
// plane are compared.
void StructureMap::dropHiddenFaces() {
  constexpr double kPlaneTolerance_m = 1e-4;
  auto key = [&](const Face& f) {
    // The plane up to orientation: the normal made to point into one half-space.
    Vec3 n = f.normal;
    if (n.x() < -1e-9 || (std::abs(n.x()) <= 1e-9 && (n.y() < -1e-9 || (std::abs(n.y()) <= 1e-9 && n.z() < 0))))
      n = -n;
    const double d = n.dot(f.a);
    auto q = [](double v, double step) { return static_cast<long long>(std::llround(v / step)); };
    return std::tuple<long long, long long, long long, long long>(q(n.x(), 1e-3), q(n.y(), 1e-3),
                                                                  q(n.z(), 1e-3), q(d, 1e-2));
  };
  std::map<std::tuple<long long, long long, long long, long long>, std::vector<std::size_t>> planes;
  for (std::size_t i = 0; i < faces_.size(); ++i) planes[key(faces_[i])].push_back(i);
  std::vector<bool> hidden(faces_.size(), false);
  for (const auto& [plane, members] : planes) {
    for (std::size_t i : members) {
      const Face& f = faces_[i];
      const Vec3 centroid = (f.a + f.b + f.c) / 3.0;
      for (std::size_t j : members) {
        const Face& g = faces_[j];
        if (f.terrain != g.terrain || f.normal.dot(g.normal) > -0.999) continue;
        if (std::abs(g.normal.dot(centroid - g.a)) > kPlaneTolerance_m) continue;
        if (geometry::distanceToTriangle(centroid, g.a, g.b, g.c) > kPlaneTolerance_m) continue;
        hidden[i] = true;
        break;
      }
    }
  }
  std::vector<Face> kept;
  kept.reserve(faces_.size());
  for (std::size_t i = 0; i < faces_.size(); ++i)
    if (!hidden[i]) kept.push_back(faces_[i]);
  faces_ = std::move(kept);
}

std::optional<std::size_t> StructureMap::cellOf(const Vec3& point) const {
  if (cell_begin_.empty() || !point.allFinite()) return std::nullopt;
  std::size_t index = 0;
  for (int axis = 2; axis >= 0; --axis) {
    const double u = (point[axis] - grid_bounds_.min[axis]) / config_.cell_m;
    if (!(u >= 0.0) || u >= dims_[axis]) return std::nullopt;
    index = index * static_cast<std::size_t>(dims_[axis]) + static_cast<std::size_t>(u);
  }
  return index;
}

MapMatch StructureMap::match(const Face& f, const Vec3& point) const {
  MapMatch m;
  m.closest = geometry::closestPointOnTriangle(point, f.a, f.b, f.c);
  m.distance_m = (point - m.closest).norm();
  m.normal = f.normal;
  const Vec3 foot = point - f.normal.dot(point - f.a) * f.normal;
  m.on_face = (foot - m.closest).norm() <= kOnFaceTolerance_m;
  m.terrain = f.terrain;
  return m;
}

std::optional<MapMatch> StructureMap::nearest(const Vec3& point) const {
  return nearestSeenFrom(point, Vec3::Constant(std::numeric_limits<double>::quiet_NaN()));
}

std::optional<MapMatch> StructureMap::nearestSeenFrom(const Vec3& point,
                                                      const Vec3& viewpoint) const {
  const auto cell = cellOf(point);
  if (!cell) return std::nullopt;
  const bool any_side = !viewpoint.allFinite();
  const Vec3 ray = any_side ? Vec3::Zero() : Vec3((point - viewpoint).normalized());
  std::optional<MapMatch> best;
  for (std::uint32_t k = cell_begin_[*cell]; k < cell_begin_[*cell + 1]; ++k) {
    const Face& face = faces_[cell_faces_[k]];
    if (!any_side && (face.normal.dot(viewpoint - face.a) <= 0.0 ||
                      std::abs(face.normal.dot(ray)) < kMinIncidence))
      continue;
    MapMatch m = match(face, point);
    // Of two faces at the same distance (an edge shared by two triangles of one face, or a
    // corner), the one the point lies over is the plane it is on.
    if (!best || m.distance_m < best->distance_m - 1e-9 ||
        (m.distance_m <= best->distance_m + 1e-9 && m.on_face && !best->on_face))
      best = m;
  }
  if (best && best->distance_m > config_.band_m) return std::nullopt;
  return best;
}

void StructureMap::near(const Vec3& point, double radius_m, std::vector<MapMatch>& out) const {
  out.clear();
  const auto cell = cellOf(point);
  if (!cell) return;
  const double radius = std::min(radius_m, config_.band_m);
  for (std::uint32_t k = cell_begin_[*cell]; k < cell_begin_[*cell + 1]; ++k) {
    const MapMatch m = match(faces_[cell_faces_[k]], point);
    if (m.distance_m <= radius) out.push_back(m);
  }
}

}  // namespace bi::localization
