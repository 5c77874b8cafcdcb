#include "sim/clutter.hpp"

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace bi::sim {
namespace {

using geometry::Vec3;

constexpr int kPrismSides = 8;

std::vector<Vec3> ring(const Vec3& centre, double radius, double z) {
  std::vector<Vec3> out;
  out.reserve(kPrismSides);
  for (int i = 0; i < kPrismSides; ++i) {
    const double angle = 2.0 * geometry::kPi * i / kPrismSides;
    out.emplace_back(centre.x() + radius * std::cos(angle), centre.y() + radius * std::sin(angle),
                     z);
  }
  return out;
}

std::uint32_t addPart(bridge::Solids& solids, std::string name) {
  solids.parts.push_back({bridge::SolidKind::Clutter, std::move(name)});
  return static_cast<std::uint32_t>(solids.parts.size() - 1);
}

void appendTree(bridge::Solids& solids, const TreeConfig& tree, const std::string& name) {
  const std::uint32_t tag = addPart(solids, name);
  const double z0 = tree.base_m.z();
  const double crown_bottom = z0 + tree.height_m - tree.crown_height_m;
  const double trunk_top = tree.crown_height_m > 0.0 ? crown_bottom : z0 + tree.height_m;
  if (trunk_top > z0) {
    geometry::appendLoft(solids.mesh, ring(tree.base_m, tree.trunk_radius_m, z0),
                         ring(tree.base_m, tree.trunk_radius_m, trunk_top), tag);
  }
  if (tree.crown_height_m > 0.0 && tree.crown_radius_m > 0.0) {
    geometry::appendLoft(solids.mesh, ring(tree.base_m, tree.crown_radius_m, crown_bottom),
                         ring(tree.base_m, tree.crown_radius_m, z0 + tree.height_m), tag);
  }
}

}  // namespace

void appendClutter(bridge::Solids& solids, const ClutterConfig& clutter) {
  validate(clutter);
  for (std::size_t i = 0; i < clutter.trees.size(); ++i) {
    appendTree(solids, clutter.trees[i], "tree " + std::to_string(i + 1));
  }
  for (std::size_t i = 0; i < clutter.structures.size(); ++i) {
    const std::uint32_t tag = addPart(solids, "structure " + std::to_string(i + 1));
    geometry::appendBox(solids.mesh, clutter.structures[i].min_m, clutter.structures[i].max_m,
                        tag);
  }
  std::mt19937_64 rng(clutter.random_seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < clutter.random_trees; ++i) {
    const Vec3& lo = clutter.random_region_min_m;
    const Vec3& hi = clutter.random_region_max_m;
    TreeConfig tree;
    tree.base_m = Vec3(lo.x() + unit(rng) * (hi.x() - lo.x()),
                       lo.y() + unit(rng) * (hi.y() - lo.y()), lo.z());
    tree.height_m = 6.0 + 14.0 * unit(rng);
    tree.trunk_radius_m = 0.15 + 0.25 * unit(rng);
    tree.crown_radius_m = 1.5 + 2.5 * unit(rng);
    tree.crown_height_m = 0.5 * tree.height_m;
    appendTree(solids, tree, "random tree " + std::to_string(i + 1));
  }
}

}  // namespace bi::sim
