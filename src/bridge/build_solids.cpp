// Model → closed solids for ray casting: per span a box girder and a deck slab lofted between
// sampled cross-sections, a box per column and abutment, and a terrain slab.

#include <algorithm>
#include <string>

#include "bridge/model.hpp"
#include "bridge/surface_ids.hpp"

namespace bi::bridge {
namespace {

using geometry::Vec3;

// The terrain reaches this far beyond the bridge in x and y, so that LiDAR rays that miss the
// structure still find the ground as they would on site.
constexpr double kTerrainMargin_m = 100.0;
constexpr double kTerrainThickness_m = 5.0;

std::uint32_t addPart(Solids& solids, SolidKind kind, std::string name) {
  solids.parts.push_back({kind, std::move(name)});
  return static_cast<std::uint32_t>(solids.parts.size() - 1);
}

std::vector<Vec3> boxSection(const Model& model, double x) {
  const double bottom = model.bottomHalfWidth(x);
  const double top = model.webTopHalfWidth();
  const double z_bottom = model.girderBottomZ(x);
  const double z_top = model.deckUndersideZ(x);
  return {Vec3(x, -bottom, z_bottom), Vec3(x, bottom, z_bottom), Vec3(x, top, z_top),
          Vec3(x, -top, z_top)};
}

std::vector<Vec3> deckSection(const Model& model, double x) {
  const double half = 0.5 * model.girder.deck_width_m;
  const double z_bottom = model.deckUndersideZ(x);
  const double z_top = model.deckTopZ(x);
  return {Vec3(x, -half, z_bottom), Vec3(x, half, z_bottom), Vec3(x, half, z_top),
          Vec3(x, -half, z_top)};
}

void appendLofts(geometry::TriangleMesh& mesh, const std::vector<double>& stations,
                 std::vector<Vec3> (*section)(const Model&, double), const Model& model,
                 std::uint32_t tag) {
  for (std::size_t i = 0; i + 1 < stations.size(); ++i) {
    geometry::appendLoft(mesh, section(model, stations[i]), section(model, stations[i + 1]), tag);
  }
}

}  // namespace

Solids buildSolids(const Model& model) {
  Solids solids;
  if (model.supports.size() < 2) return solids;
  for (std::size_t span = 0; span < model.spanCount(); ++span) {
    const double x0 = span == 0 ? model.girderStartX() : model.supports[span].x_m;
    const bool last = span + 1 == model.spanCount();
    const double x1 = last ? model.girderEndX() : model.supports[span + 1].x_m;
    std::vector<double> stations;
    auto add = [&](const std::vector<double>& more) {
      for (const double x : more) {
        if (stations.empty() || x > stations.back() + 1e-9) stations.push_back(x);
      }
    };
    const double node0 = model.supports[span].x_m;
    const double node1 = model.supports[span + 1].x_m;
    if (x0 < node0) add(stationsBetween(model, x0, node0));
    add(stationsBetween(model, node0, node1));
    if (x1 > node1) add(stationsBetween(model, node1, x1));
    const std::string number = std::to_string(span + 1);
    appendLofts(solids.mesh, stations, &boxSection, model,
                addPart(solids, SolidKind::Girder, "girder span " + number));
    appendLofts(solids.mesh, stations, &deckSection, model,
                addPart(solids, SolidKind::Deck, "deck span " + number));
  }
  std::size_t position = 0;
  for (std::size_t i = 0; i < model.supports.size(); ++i) {
    const Support& support = model.supports[i];
    const geometry::Aabb box = model.columnBox(i);
    if (support.kind == SupportKind::Column) {
      const std::uint32_t tag =
          addPart(solids, SolidKind::Column, "column " + positionLetters(position++));
      geometry::appendBox(solids.mesh, box.min, box.max, tag);
    } else {
      const std::uint32_t tag =
          addPart(solids, SolidKind::Abutment, "abutment " + std::to_string(i + 1));
      geometry::appendBox(solids.mesh, box.min, box.max, tag);
    }
    if (i < model.spanCount()) ++position;
  }

  // Terrain: a slab under the ground polyline, lofted between consecutive terrain stations.
  const geometry::Aabb structure = model.bounds();
  const double x_min = structure.min.x() - kTerrainMargin_m;
  const double x_max = structure.max.x() + kTerrainMargin_m;
  const double y_half = std::max(-structure.min.y(), structure.max.y()) + kTerrainMargin_m;
  std::vector<double> xs{x_min};
  if (!model.terrain.empty()) {
    for (const auto& point : model.terrain) xs.push_back(point.x_m);
  } else {
    for (const auto& support : model.supports) xs.push_back(support.x_m);
  }
  xs.push_back(x_max);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  xs.erase(std::remove_if(xs.begin(), xs.end(), [&](double x) { return x < x_min || x > x_max; }),
           xs.end());
  double z_low = structure.min.z();
  for (const double x : xs) z_low = std::min(z_low, model.groundZ(x));
  const double z_base = z_low - kTerrainThickness_m;
  const std::uint32_t terrain = addPart(solids, SolidKind::Terrain, "terrain");
  auto section = [&](double x) {
    const double z = model.groundZ(x);
    return std::vector<Vec3>{Vec3(x, -y_half, z_base), Vec3(x, y_half, z_base), Vec3(x, y_half, z),
                             Vec3(x, -y_half, z)};
  };
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    geometry::appendLoft(solids.mesh, section(xs[i]), section(xs[i + 1]), terrain);
  }
  return solids;
}

}  // namespace bi::bridge
