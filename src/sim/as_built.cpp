#include "sim/as_built.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "sim/sample_noise.hpp"

namespace bi::sim {
namespace {

using bridge::Model;
using bridge::SupportKind;

constexpr double kClampSigmas = 3.0;
// Of the clear gap between two neighbouring supports, each may take this much by moving and
// this much again by growing: the gap keeps at least 60 % of itself.
constexpr double kGapShare = 0.1;
constexpr double kSizeShare = 0.2;    // a width or depth changes by at most 20 %
constexpr double kAcrossShare = 0.25;  // a column moves across by at most 1/4 of its bearing
constexpr int kHalvings = 10;
constexpr double kSoffitAboveGround_m = 0.5;  // the description's own rule
constexpr double kLaunchMargin_m = 1.0;

double clampAbs(double value, double limit) { return std::clamp(value, -limit, limit); }

// The standard normal draws, in a fixed order, clamped to 3 sigma: the same seed, the same
// bridge, whatever the sigmas.
struct Draws {
  struct Support {
    double along = 0, across = 0, width = 0, depth = 0;
  };
  std::vector<Support> supports;
  std::vector<double> girder_depths;
  double mid_depth = 0, bottom_width = 0, deck_width = 0, deck = 0, grade = 0;
};

Draws draw(const Model& nominal, std::uint64_t seed) {
  SampleNoise noise(seed);
  auto z = [&] { return std::clamp(noise.gaussian(), -kClampSigmas, kClampSigmas); };
  Draws d;
  for (std::size_t i = 0; i < nominal.supports.size(); ++i) {
    Draws::Support s;
    s.along = z();
    s.across = z();
    s.width = z();
    s.depth = z();
    d.supports.push_back(s);
  }
  for (std::size_t i = 0; i < nominal.girder.depth_at_supports_m.size(); ++i) {
    d.girder_depths.push_back(z());
  }
  d.mid_depth = z();
  d.bottom_width = z();
  d.deck_width = z();
  d.deck = z();
  d.grade = z();
  return d;
}

// The clear distance between support i's faces and its neighbours' (inf at the ends).
double clearGap(const Model& m, std::size_t i) {
  double gap = std::numeric_limits<double>::infinity();
  const auto& s = m.supports;
  if (i > 0) gap = std::min(gap, (s[i].x_m - 0.5 * s[i].width_m) - (s[i - 1].x_m + 0.5 * s[i - 1].width_m));
  if (i + 1 < s.size()) {
    gap = std::min(gap, (s[i + 1].x_m - 0.5 * s[i + 1].width_m) - (s[i].x_m + 0.5 * s[i].width_m));
  }
  return std::max(gap, 0.0);
}

double topWidth(const bridge::Girder& g, double min_depth) {
  return g.bottom_width_m + 2.0 * (min_depth - g.deck_thickness_m) * std::tan(g.web_inclination_rad);
}

std::pair<double, double> depthRange(const bridge::Girder& g) {
  double lo = *std::min_element(g.depth_at_supports_m.begin(), g.depth_at_supports_m.end());
  double hi = *std::max_element(g.depth_at_supports_m.begin(), g.depth_at_supports_m.end());
  if (g.mid_span_depth_m) {
    lo = std::min(lo, *g.mid_span_depth_m);
    hi = std::max(hi, *g.mid_span_depth_m);
  }
  return {lo, hi};
}

void perturbSupports(const Model& nominal, const AsBuiltSigmas& sg, const Draws& d, double scale,
                     AsBuiltBridge& out) {
  Model& m = out.model;
  out.support_y_m.assign(m.supports.size(), 0.0);
  for (std::size_t i = 0; i < m.supports.size(); ++i) {
    const bridge::Support& n = nominal.supports[i];
    bridge::Support& s = m.supports[i];
    const double room = kGapShare * clearGap(nominal, i);
    const double dx = clampAbs(scale * sg.pier_along_m * d.supports[i].along, room);
    const double dw = 2.0 * clampAbs(0.5 * clampAbs(scale * sg.size_m * d.supports[i].width,
                                                    kSizeShare * n.width_m),
                                     room);
    s.x_m = n.x_m + dx;
    s.width_m = n.width_m + dw;
    s.depth_m = n.depth_m + clampAbs(scale * sg.size_m * d.supports[i].depth, kSizeShare * n.depth_m);
    // The ground under a moved support is the terrain's there (without terrain the supports'
    // own elevations are the ground, and move with them).
    if (!nominal.terrain.empty()) s.ground_z_m = n.ground_z_m + nominal.groundZ(s.x_m) - nominal.groundZ(n.x_m);
    if (s.kind == SupportKind::Column) {
      const double bearing = std::min(n.depth_m, nominal.girder.bottom_width_m);
      out.support_y_m[i] = clampAbs(scale * sg.pier_across_m * d.supports[i].across, kAcrossShare * bearing);
    }
  }
}

void perturbGirder(const Model& nominal, const AsBuiltSigmas& sg, const Draws& d, double scale,
                   Model& m) {
  const bridge::Girder& n = nominal.girder;
  bridge::Girder& g = m.girder;
  const double size = scale * sg.size_m;
  // A constant-depth girder is cast to one form: one draw for its whole length.
  const auto& depths = n.depth_at_supports_m;
  const bool constant = std::all_of(depths.begin(), depths.end(), [&](double v) { return v == depths[0]; });
  for (std::size_t i = 0; i < g.depth_at_supports_m.size(); ++i) {
    const double web = depths[i] - n.deck_thickness_m;
    const double z = constant ? d.girder_depths[0] : d.girder_depths[i];
    g.depth_at_supports_m[i] = depths[i] + clampAbs(size * z, kSizeShare * web);
  }
  if (n.mid_span_depth_m) {
    const double web = *n.mid_span_depth_m - n.deck_thickness_m;
    g.mid_span_depth_m = *n.mid_span_depth_m + clampAbs(size * d.mid_depth, kSizeShare * web);
  }
  g.bottom_width_m = n.bottom_width_m + clampAbs(size * d.bottom_width, kSizeShare * n.bottom_width_m);
  // The overhangs change with the deck's width, never below the box's top.
  const double top = topWidth(g, depthRange(g).first);
  g.deck_width_m = std::max(n.deck_width_m + clampAbs(size * d.deck_width, kSizeShare * n.deck_width_m), top);
  m.profile.start_z_m = nominal.profile.start_z_m + scale * sg.deck_elevation_m * d.deck;
  // Adding the same change to both grades tilts the whole profile (a vertical curve's grade
  // runs linearly between them), so every station's deck moves by Δgrade · x.
  const double dgrade = scale * sg.grade_pct * d.grade / 100.0;
  m.profile.grade = nominal.profile.grade + dgrade;
  if (m.profile.curve) m.profile.curve->end_grade = nominal.profile.curve->end_grade + dgrade;
}

AsBuiltBridge build(const Model& nominal, const AsBuiltSigmas& sigmas, const Draws& d,
                    double scale) {
  AsBuiltBridge out;
  out.nominal = nominal;
  out.model = nominal;
  out.scale = scale;
  perturbSupports(nominal, sigmas, d, scale, out);
  perturbGirder(nominal, sigmas, d, scale, out.model);
  return out;
}

// The launch must stay where the vehicle can stand: clear of every support as built, when it
// was clear of them as described.
bool launchClear(const Model& nominal, const AsBuiltBridge& b) {
  if (!nominal.launch) return true;
  const geometry::Vec3& p = *nominal.launch;
  for (std::size_t i = 0; i < nominal.supports.size(); ++i) {
    auto near = [&](const geometry::Aabb& box, double y) {
      const double dx = std::max({box.min.x() - p.x(), 0.0, p.x() - box.max.x()});
      const double dy = std::max({box.min.y() + y - p.y(), 0.0, p.y() - box.max.y() - y});
      return std::hypot(dx, dy) < kLaunchMargin_m;
    };
    if (!near(nominal.columnBox(i), 0.0) && near(b.model.columnBox(i), b.support_y_m[i])) return false;
  }
  return true;
}

std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

void validate(const AsBuiltConfig& c, const SourceLocation& where) {
  auto check = [&](double value, double hi, const char* field) {
    if (!(value >= 0.0 && value <= hi)) {
      throw InputError(where, field, fmt::format("{} = {:g} is outside [0, {:g}]", field, value, hi));
    }
  };
  check(c.error_m, 10.0, "as_built.error_m");
  if (!std::isnan(c.pier_along_m)) check(c.pier_along_m, 10.0, "as_built.pier_along_m");
  if (!std::isnan(c.pier_across_m)) check(c.pier_across_m, 10.0, "as_built.pier_across_m");
  if (!std::isnan(c.size_m)) check(c.size_m, 10.0, "as_built.size_m");
  if (!std::isnan(c.deck_elevation_m)) check(c.deck_elevation_m, 10.0, "as_built.deck_elevation_m");
  if (!std::isnan(c.grade_pct)) check(c.grade_pct, 5.0, "as_built.grade_pct");
}

bool AsBuiltSigmas::zero() const {
  return pier_along_m == 0.0 && pier_across_m == 0.0 && size_m == 0.0 && deck_elevation_m == 0.0 &&
         grade_pct == 0.0;
}

AsBuiltSigmas resolveSigmas(const AsBuiltConfig& c, const Model& nominal) {
  const double m = c.error_m;
  const double length = std::max(nominal.girderEndX() - nominal.girderStartX(), 1.0);
  auto given = [](double value, double fallback) { return std::isnan(value) ? fallback : value; };
  AsBuiltSigmas s;
  s.pier_along_m = given(c.pier_along_m, m);
  s.pier_across_m = given(c.pier_across_m, m);
  s.size_m = given(c.size_m, 0.5 * m);
  s.deck_elevation_m = given(c.deck_elevation_m, m);
  s.grade_pct = given(c.grade_pct, 100.0 * m / length);
  return s;
}

std::uint64_t asBuiltSeed(const AsBuiltConfig& c, std::uint64_t sim_seed) {
  if (c.has_seed) return c.seed;
  // A stream of its own, far from the simulator's (splitmix64 of seed and a fixed stream id).
  return mix(sim_seed + 0x9e3779b97f4a7c15ULL * 0xa5b1ULL);
}

std::string geometryProblem(const Model& m) {
  const auto& s = m.supports;
  for (std::size_t i = 1; i < s.size(); ++i) {
    if ((s[i].x_m - 0.5 * s[i].width_m) - (s[i - 1].x_m + 0.5 * s[i - 1].width_m) < 0.0) {
      return fmt::format("supports {} and {} overlap", i, i + 1);
    }
  }
  const auto [min_depth, max_depth] = depthRange(m.girder);
  const bridge::Girder& g = m.girder;
  if (g.deck_thickness_m >= min_depth) return "the deck is as thick as the girder";
  const double top = topWidth(g, min_depth);
  if (top - 2.0 * (max_depth - g.deck_thickness_m) * std::tan(g.web_inclination_rad) < 0.1) {
    return "the webs meet above the soffit";
  }
  if (g.deck_width_m < top - 1e-9) return "the deck is narrower than the box";
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (m.girderBottomZ(s[i].x_m) - s[i].ground_z_m < kSoffitAboveGround_m) {
      return fmt::format("the soffit over support {} is within {} m of the ground", i + 1,
                         kSoffitAboveGround_m);
    }
  }
  for (const auto& p : m.terrain) {
    if (p.x_m >= m.girderStartX() && p.x_m <= m.girderEndX() && p.z_m >= m.girderBottomZ(p.x_m)) {
      return fmt::format("the terrain at x {:g} m reaches the soffit", p.x_m);
    }
  }
  return {};
}

AsBuiltBridge perturb(const Model& nominal, const AsBuiltSigmas& sigmas, std::uint64_t seed) {
  const Draws d = draw(nominal, seed);
  double scale = 1.0;
  for (int attempt = 0; attempt <= kHalvings; ++attempt, scale *= 0.5) {
    AsBuiltBridge b = build(nominal, sigmas, d, scale);
    if (geometryProblem(b.model).empty() && launchClear(nominal, b)) {
      b.sigmas = sigmas;
      b.seed = seed;
      return b;
    }
  }
  AsBuiltBridge b = build(nominal, sigmas, d, 0.0);
  b.sigmas = sigmas;
  b.seed = seed;
  return b;
}

bridge::Solids asBuiltSolids(const AsBuiltBridge& b) {
  bridge::Solids solids = bridge::buildSolids(b.model);
  // buildSolids adds one part per support, in order, after the girder's: the k-th column or
  // abutment part is support k.
  std::vector<std::uint32_t> support_part;
  for (std::uint32_t p = 0; p < solids.parts.size(); ++p) {
    const auto kind = solids.parts[p].kind;
    if (kind == bridge::SolidKind::Column || kind == bridge::SolidKind::Abutment) support_part.push_back(p);
  }
  if (support_part.size() != b.model.supports.size()) {
    throw std::logic_error("asBuiltSolids: one solid part per support expected");
  }
  auto& mesh = solids.mesh;
  for (std::size_t k = 0; k < support_part.size(); ++k) {
    if (b.support_y_m[k] == 0.0) continue;
    std::set<std::uint32_t> moved;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      if (mesh.tags[t] != support_part[k]) continue;
      for (const std::uint32_t v : {mesh.triangles[t].a, mesh.triangles[t].b, mesh.triangles[t].c}) {
        moved.insert(v);
      }
    }
    for (const std::uint32_t v : moved) mesh.vertices[v].y() += b.support_y_m[k];
  }
  return solids;
}

bridge::Surfaces asBuiltSurfaces(const AsBuiltBridge& b) {
  bridge::Surfaces surfaces = bridge::buildSurfaces(b.model);
  // A column's faces move across with it: the surface whose centre stands over the support.
  for (auto& surface : surfaces.surfaces) {
    if (surface.kind != bridge::SurfaceKind::Column || surface.polygon.vertices.empty()) continue;
    geometry::Vec3 centre = geometry::Vec3::Zero();
    for (const auto& v : surface.polygon.vertices) centre += v;
    centre /= static_cast<double>(surface.polygon.vertices.size());
    for (std::size_t i = 0; i < b.model.supports.size(); ++i) {
      const auto& s = b.model.supports[i];
      if (std::abs(centre.x() - s.x_m) > 0.5 * s.width_m + 1e-6 || b.support_y_m[i] == 0.0) continue;
      for (auto& v : surface.polygon.vertices) v.y() += b.support_y_m[i];
      for (auto& node : surface.nodes) node.position.y() += b.support_y_m[i];
    }
  }
  return surfaces;
}

}  // namespace bi::sim
