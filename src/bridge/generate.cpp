#include "bridge/generate.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "bridge/load.hpp"
#include "bridge/model.hpp"
#include "core/input_error.hpp"
#include "geometry/types.hpp"

namespace bi::bridge {
namespace {

// Portable draws: the engine's output is fixed by the standard, our transforms of it are ours.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : engine_(splitMix(seed)) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  bool chance(double p) { return unit() < p; }
  int integer(int lo, int hi) {  // inclusive
    const int n = hi - lo + 1;
    return lo + std::min(n - 1, static_cast<int>(std::floor(unit() * n)));
  }

 private:
  // Consecutive seeds give unrelated streams.
  static std::uint64_t splitMix(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
  }
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  std::mt19937_64 engine_;
};

// Values are drawn at the precision they are written with, so the file is exactly the
// bridge the generator checked.
double roundTo(double value, double step) { return std::round(value / step) * step; }

// The distribution (docs/bridge-format.md, "Generated bridges").
constexpr double kMinSpan_m = 20.0, kMaxSpan_m = 120.0;
constexpr double kMinPierHeight_m = 6.0, kMaxPierHeight_m = 60.0;
constexpr double kMaxGradePct = 6.0;
constexpr double kMinStandoff_m = 3.5, kMaxStandoff_m = 6.0;
// Under an inspected soffit the ground stays this far below its sweep: the planner's default
// sweep clearance (3 m, planning.sweep_clearance_m) and half a metre, so the soffit can be
// flown at all.
constexpr double kGroundBelowSoffitSweep_m = 3.5;
// Elsewhere under the girder the ground stays at least this far below the soffit.
constexpr double kMinGroundUnderGirder_m = 1.0;
// An approach embankment falls from an abutment's seat at 1:2 towards the span.
constexpr double kEmbankmentSlope = 0.5;
// The soffit keeps at least this width where a haunched girder with leaning webs is deepest.
constexpr double kMinSoffitWidth_m = 1.0;
// The side sweep stays at least this far above the soffit where the girder is shallowest:
// the format refuses nodes less than 1 m above a support's top.
constexpr double kSweepAboveSoffit_m = 1.05;

enum class TerrainKind { Flat, Sloping, Valley, RiverDip };
const char* terrainName(TerrainKind kind) {
  switch (kind) {
    case TerrainKind::Flat: return "flat";
    case TerrainKind::Sloping: return "sloping";
    case TerrainKind::Valley: return "valley";
    case TerrainKind::RiverDip: return "river dip";
  }
  return "flat";
}

// The ground's shape before it is placed in elevation; `relief` scales its slopes and depths
// (and the deck's grades) down when the piers would otherwise leave 6-60 m.
struct TerrainShape {
  TerrainKind kind = TerrainKind::Flat;
  double slope = 0.0;         // sloping, river dip: rise over run
  double valley_depth_m = 0;  // valley: depth at its middle
  double x0 = 0.0, x1 = 0.0;  // valley: its extent
  double channel_x = 0.0, channel_depth_m = 0.0, channel_bottom_m = 0.0;  // river dip
  double relief = 1.0;

  double at(double x) const {
    double z = slope * relief * x;
    if (kind == TerrainKind::Valley && x > x0 && x < x1) {
      z -= relief * valley_depth_m * std::sin(geometry::kPi * (x - x0) / (x1 - x0));
    }
    if (kind == TerrainKind::RiverDip) {
      // A trapezoidal channel with 1:2 banks.
      const double depth = relief * channel_depth_m;
      const double from_edge = std::abs(x - channel_x) - 0.5 * channel_bottom_m;
      z -= std::clamp(depth - kEmbankmentSlope * from_edge, 0.0, depth);
    }
    return z;
  }
};

struct Drawn {
  Model model;
  TerrainShape terrain;
  std::vector<double> seat_height_m;  // per support: abutments' seat above the ground in front
  double overhang_m = 0.0;
  double main_span_m = 0.0;
  bool per_kind_standoff = false;
  std::string girder_note;
  std::string profile_note;
};

void drawSupports(Draw& draw, Drawn& d) {
  const int spans = draw.integer(1, 9);
  d.main_span_m = roundTo(draw.uniform(kMinSpan_m, kMaxSpan_m), 0.5);
  const bool regular = draw.chance(0.7);  // a main span with shorter end spans, or any lengths
  std::vector<double> lengths;
  for (int i = 0; i < spans; ++i) {
    const bool end = spans > 2 && (i == 0 || i == spans - 1);
    const double length = regular ? d.main_span_m * (end ? draw.uniform(0.6, 0.9)
                                                         : draw.uniform(0.9, 1.1))
                                  : draw.uniform(kMinSpan_m, kMaxSpan_m);
    lengths.push_back(roundTo(std::clamp(length, kMinSpan_m, kMaxSpan_m), 0.5));
  }
  const double pier_width = roundTo(draw.uniform(1.5, 5.0), 0.1);
  const double pier_depth = roundTo(draw.uniform(3.0, 9.0), 0.1);
  const bool piers_alike = draw.chance(0.7);
  const std::array<bool, 2> abutment = {draw.chance(0.6), draw.chance(0.6)};
  double x = 0.0;
  for (int i = 0; i <= spans; ++i) {
    Support s;
    const bool is_end = i == 0 || i == spans;
    s.kind = is_end && abutment[i == 0 ? 0 : 1] ? SupportKind::Abutment : SupportKind::Column;
    if (s.kind == SupportKind::Abutment) {
      s.width_m = roundTo(draw.uniform(3.0, 8.0), 0.1);
      s.depth_m = 0.0;  // set once the deck's width is known
    } else {
      s.width_m = piers_alike ? pier_width : roundTo(draw.uniform(1.5, 5.0), 0.1);
      s.depth_m = piers_alike ? pier_depth : roundTo(draw.uniform(3.0, 9.0), 0.1);
    }
    s.x_m = x;
    d.model.supports.push_back(s);
    if (i < spans) x += lengths[static_cast<std::size_t>(i)];
  }
}

void drawGirder(Draw& draw, Drawn& d) {
  Girder& g = d.model.girder;
  const std::size_t n = d.model.supports.size();
  const double mid = roundTo(draw.uniform(1.8, 5.0), 0.05);
  double deepest = mid;
  if (draw.chance(0.5)) {
    g.depth_at_supports_m.assign(n, mid);
    d.girder_note = fmt::format("constant depth {:.2f} m", mid);
  } else {
    g.haunch = draw.chance(0.5) ? Haunch::Linear : Haunch::Parabolic;
    const double over_piers = roundTo(mid * draw.uniform(1.1, 2.2), 0.05);
    deepest = over_piers;
    for (std::size_t i = 0; i < n; ++i) {
      const bool end = i == 0 || i + 1 == n;
      const bool abutment = d.model.supports[i].kind == SupportKind::Abutment;
      g.depth_at_supports_m.push_back(end ? (abutment ? mid : roundTo(draw.uniform(mid, over_piers), 0.05))
                                          : over_piers);
    }
    // Most haunches reach their shallowest at mid-span; some vary support to support.
    if (n > 2 && draw.chance(0.2)) {
      for (std::size_t i = 1; i + 1 < n; ++i) {
        g.depth_at_supports_m[i] = roundTo(draw.uniform(mid, over_piers), 0.05);
      }
      // The shallowest section is still the drawn one: it sets the webs and the sweep height.
      auto shallowest_support = std::min_element(g.depth_at_supports_m.begin(), g.depth_at_supports_m.end());
      *shallowest_support = mid;
    } else {
      g.mid_span_depth_m = mid;
    }
    deepest = *std::max_element(g.depth_at_supports_m.begin(), g.depth_at_supports_m.end());
    d.girder_note = fmt::format("haunched ({}), {:.2f} m shallowest, {:.2f} m deepest",
                                g.haunch == Haunch::Linear ? "linear" : "parabolic", mid,
                                deepest);
  }
  double shallowest = *std::min_element(g.depth_at_supports_m.begin(), g.depth_at_supports_m.end());
  if (g.mid_span_depth_m) shallowest = std::min(shallowest, *g.mid_span_depth_m);
  g.bottom_width_m = roundTo(draw.uniform(3.0, 8.0), 0.1);
  g.deck_thickness_m = roundTo(draw.uniform(0.2, 0.35), 0.01);
  double inclination_deg = draw.chance(0.4) ? 0.0 : draw.uniform(0.0, 20.0);
  // Leaning webs narrow the soffit where the girder is deeper: keep it a real flange.
  if (deepest > shallowest) {
    const double max_tan = (g.bottom_width_m - kMinSoffitWidth_m) / (2.0 * (deepest - shallowest));
    inclination_deg = std::min(inclination_deg, geometry::radToDeg(std::atan(max_tan)));
  }
  inclination_deg = std::floor(inclination_deg * 2.0) / 2.0;
  g.web_inclination_rad = geometry::degToRad(inclination_deg);
  g.deck_width_m = 2.0 * d.model.webTopHalfWidth();
  d.overhang_m = draw.chance(0.3) ? 0.0 : roundTo(draw.uniform(0.5, 5.0), 0.1);
  // Rounded up so that the deck is never narrower than the box's top.
  g.deck_width_m = std::ceil((g.deck_width_m + 2.0 * d.overhang_m) * 10.0 - 1e-6) / 10.0;
  for (auto& s : d.model.supports) {
    if (s.kind == SupportKind::Abutment) {
      s.depth_m = roundTo(g.deck_width_m + draw.uniform(0.0, 4.0), 0.1);
    }
  }
  d.girder_note += fmt::format("; webs {:.1f} deg; deck {:.1f} m wide ({})", inclination_deg,
                               g.deck_width_m,
                               d.overhang_m > 0 ? fmt::format("{:.1f} m overhangs", d.overhang_m)
                                                : std::string("flush"));
}

void drawInspection(Draw& draw, Drawn& d) {
  Inspection& in = d.model.inspection;
  do {
    in.left = draw.chance(0.5);
    in.right = draw.chance(0.5);
    in.bottom = draw.chance(0.5);
    in.top = draw.chance(0.5);
  } while (!in.left && !in.right && !in.bottom && !in.top);
  d.per_kind_standoff = draw.chance(0.4);
  const double all = roundTo(draw.uniform(kMinStandoff_m, kMaxStandoff_m), 0.1);
  in.standoff = {all, all, all, all};
  if (d.per_kind_standoff) {
    for (double* s : {&in.standoff.girder_m, &in.standoff.column_m, &in.standoff.bottom_m,
                      &in.standoff.top_m}) {
      *s = roundTo(draw.uniform(kMinStandoff_m, kMaxStandoff_m), 0.1);
    }
  }
  // The paper flies 2.5 m under a 4 m girder's top; shallower girders need their sweep higher.
  const auto& depths = d.model.girder.depth_at_supports_m;
  double shallowest = *std::min_element(depths.begin(), depths.end());
  if (d.model.girder.mid_span_depth_m) shallowest = std::min(shallowest, *d.model.girder.mid_span_depth_m);
  const double below = std::min(shallowest * draw.uniform(0.4, 0.65), shallowest - kSweepAboveSoffit_m);
  in.sweep_below_top_m = std::floor(std::max(0.3, below) * 20.0) / 20.0;
}

void drawProfile(Draw& draw, Drawn& d, double length) {
  Profile& p = d.model.profile;
  p.grade = roundTo(draw.uniform(-kMaxGradePct, kMaxGradePct), 0.1) / 100.0;
  d.profile_note = fmt::format("grade {:+.1f} %", 100.0 * p.grade);
  if (draw.chance(0.4) && length > 40.0) {
    VerticalCurve c;
    c.start_x_m = roundTo(draw.uniform(d.model.girderStartX(), d.model.girderEndX() - 20.0), 0.5);
    c.length_m = roundTo(draw.uniform(20.0, std::max(20.0, d.model.girderEndX() - c.start_x_m)), 0.5);
    c.end_grade = roundTo(draw.uniform(-kMaxGradePct, kMaxGradePct), 0.1) / 100.0;
    p.curve = c;
    d.profile_note += fmt::format(", vertical curve at x {:.1f} m over {:.1f} m to {:+.1f} %",
                                  c.start_x_m, c.length_m, 100.0 * c.end_grade);
  }
}

TerrainShape drawTerrain(Draw& draw, const Model& m) {
  TerrainShape t;
  t.kind = static_cast<TerrainKind>(draw.integer(0, 3));
  const double x0 = m.girderStartX(), x1 = m.girderEndX();
  switch (t.kind) {
    case TerrainKind::Flat: break;
    case TerrainKind::Sloping: t.slope = draw.uniform(-0.15, 0.15); break;
    case TerrainKind::Valley:
      t.x0 = x0 - draw.uniform(0.0, 0.2) * (x1 - x0);
      t.x1 = x1 + draw.uniform(0.0, 0.2) * (x1 - x0);
      t.valley_depth_m = draw.uniform(5.0, 60.0);
      break;
    case TerrainKind::RiverDip: {
      t.slope = draw.uniform(-0.03, 0.03);
      const std::size_t span = static_cast<std::size_t>(draw.integer(0, static_cast<int>(m.spanCount()) - 1));
      const double a = m.supports[span].x_m, b = m.supports[span + 1].x_m;
      t.channel_x = a + (b - a) * draw.uniform(0.3, 0.7);
      t.channel_bottom_m = draw.uniform(5.0, 30.0);
      t.channel_depth_m = draw.uniform(2.0, 8.0);
      break;
    }
  }
  return t;
}

// How far under the soffit the ground must stay at x.
double requiredClearance(const Model& m) {
  return m.inspection.bottom ? m.inspection.standoff.bottom_m + kGroundBelowSoffitSweep_m
                             : kMinGroundUnderGirder_m;
}

// The ground: the shape placed at `offset`, blended near each abutment from the seat's ground
// into the shape along the approach embankment, held at the seat's ground beyond the bridge.
struct Ground {
  const Model* m = nullptr;
  TerrainShape shape;
  double offset = 0.0;
  std::vector<double> seat_ground;  // per support; NaN for columns

  double at(double x) const {
    double z = shape.at(x) + offset;
    const auto& s = m->supports;
    for (const std::size_t i : {std::size_t{0}, s.size() - 1}) {
      if (std::isnan(seat_ground[i])) continue;
      const double inner = i == 0 ? s[i].x_m + 0.5 * s[i].width_m : s[i].x_m - 0.5 * s[i].width_m;
      const double into = i == 0 ? x - inner : inner - x;
      if (into <= 0.0) return seat_ground[i];
      const double reach = embankmentLength(i, inner);
      if (into < reach) {
        const double t = into / reach;
        const double w = t * t * (3.0 - 2.0 * t);  // smoothstep: no kink at either end
        z = seat_ground[i] + (z - seat_ground[i]) * w;
      }
    }
    return z;
  }
  double embankmentLength(std::size_t i, double inner) const {
    const double drop = std::abs(seat_ground[i] - (shape.at(inner) + offset));
    const double span = m->spanLength(i == 0 ? 0 : m->spanCount() - 1);
    return std::clamp(drop / kEmbankmentSlope, 5.0, 0.45 * span);
  }
};

// Places the terrain and the deck in elevation: every pier 6-60 m tall, the ground clear of
// the soffit; relief and grades scaled down until that holds. False if even flat ground fails.
bool placeTerrain(Draw& draw, Drawn& d, Ground& ground) {
  Model& m = d.model;
  const double need = requiredClearance(m);
  const double min_pier = std::max(kMinPierHeight_m, need);
  // Room for the written terrain's segments to be lowered a little (clampTerrain) without a
  // pier growing past the range.
  const double max_pier = kMaxPierHeight_m - 0.5;
  const double grade0 = m.profile.grade;
  const std::optional<VerticalCurve> curve0 = m.profile.curve;
  const double seat_draw = draw.uniform(0.0, 1.0);
  const double height_draw = draw.uniform(0.0, 1.0);
  for (const double relief : {1.0, 0.75, 0.5, 0.25, 0.0}) {
    ground.shape.relief = relief;
    m.profile.grade = roundTo(grade0 * relief * 1000.0, 1.0) / 1000.0;
    if (curve0) {
      m.profile.curve = curve0;
      m.profile.curve->end_grade = roundTo(curve0->end_grade * relief * 1000.0, 1.0) / 1000.0;
    }
    // Elevation offsets that keep every pier and the ground under the girder in range.
    double lo = -1e18, hi = 1e18;
    for (const auto& s : m.supports) {
      if (s.kind != SupportKind::Column) continue;
      const double f = m.girderBottomZ(s.x_m) - ground.shape.at(s.x_m);
      hi = std::min(hi, f - min_pier);
      lo = std::max(lo, f - max_pier);
    }
    for (double x = m.girderStartX(); x <= m.girderEndX(); x += 1.0) {
      hi = std::min(hi, m.girderBottomZ(x) - ground.shape.at(x) - need);
      lo = std::max(lo, m.girderBottomZ(x) - ground.shape.at(x) - max_pier);
    }
    if (lo > hi) continue;
    ground.offset = lo + (hi - lo) * height_draw;
    ground.seat_ground.assign(m.supports.size(), std::nan(""));
    d.seat_height_m.assign(m.supports.size(), 0.0);
    for (std::size_t i = 0; i < m.supports.size(); ++i) {
      if (m.supports[i].kind != SupportKind::Abutment) continue;
      const double seat = m.inspection.bottom ? need + 3.0 * seat_draw : 2.0 + 4.0 * seat_draw;
      d.seat_height_m[i] = roundTo(seat, 0.01);
      ground.seat_ground[i] = m.girderBottomZ(m.supports[i].x_m) - d.seat_height_m[i];
    }
    // The blend near an abutment lies between two clear grounds; check it all the same.
    bool clear = true;
    for (double x = m.girderStartX(); x <= m.girderEndX() && clear; x += 0.5) {
      clear = m.girderBottomZ(x) - ground.at(x) >= need - 0.05;
    }
    if (clear) {
      d.terrain = ground.shape;
      return true;
    }
  }
  return false;
}

// The terrain polyline: every few metres where the ground bends (an abutment's embankment, a
// channel's banks), coarser elsewhere, and at the breaks.
std::vector<TerrainPoint> sampleTerrain(const Model& m, const Ground& ground) {
  const double x0 = m.girderStartX() - 100.0, x1 = m.girderEndX() + 100.0;
  std::vector<double> xs;
  const double coarse = std::max(5.0, (x1 - x0) / 150.0);
  for (double x = x0; x < x1; x += coarse) xs.push_back(x);
  xs.push_back(x1);
  constexpr double kFine_m = 2.0;
  const auto fine = [&](double from, double to) {
    for (double x = from; x < to; x += kFine_m) xs.push_back(x);
  };
  const auto& s = m.supports;
  for (const std::size_t i : {std::size_t{0}, s.size() - 1}) {
    if (std::isnan(ground.seat_ground[i])) continue;
    const double inner = i == 0 ? s[i].x_m + 0.5 * s[i].width_m : s[i].x_m - 0.5 * s[i].width_m;
    const double reach = ground.embankmentLength(i, inner);
    if (i == 0) fine(inner, inner + reach); else fine(inner - reach, inner);
  }
  for (const auto& support : s) {
    xs.push_back(support.x_m - 0.5 * support.width_m);
    xs.push_back(support.x_m);
    xs.push_back(support.x_m + 0.5 * support.width_m);
  }
  if (ground.shape.kind == TerrainKind::RiverDip) {
    const auto& t = ground.shape;
    const double half = 0.5 * t.channel_bottom_m;
    const double bank = t.relief * t.channel_depth_m / kEmbankmentSlope;
    for (const double x : {t.channel_x - half - bank, t.channel_x - half, t.channel_x + half,
                           t.channel_x + half + bank}) {
      xs.push_back(x);
    }
  }
  for (double& x : xs) x = roundTo(x, 0.1);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::vector<TerrainPoint> points;
  for (const double x : xs) points.push_back({x, roundTo(ground.at(x), 0.01)});
  return points;
}

// Keeps the terrain as written, straight between its points (a chord of a bowl lies above the
// bowl), where the smooth ground was checked: no point of it under the girder comes nearer the
// soffit than the clearance the soffit needs. Segments that do are lowered at both ends.
void clampTerrain(const Model& m, std::vector<TerrainPoint>& points) {
  const double need = requiredClearance(m);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    TerrainPoint& a = points[i];
    TerrainPoint& b = points[i + 1];
    const double from = std::max(a.x_m, m.girderStartX()), to = std::min(b.x_m, m.girderEndX());
    if (from > to) continue;
    double deficit = 0.0;
    for (double x = from;; x = std::min(to, x + 0.5)) {
      const double ground = a.z_m + (b.z_m - a.z_m) * (x - a.x_m) / (b.x_m - a.x_m);
      deficit = std::max(deficit, ground - (m.girderBottomZ(x) - need));
      if (x >= to) break;
    }
    if (deficit > 0.0) {
      const double lower = std::ceil(deficit * 100.0 + 1e-9) / 100.0;
      a.z_m = roundTo(a.z_m - lower, 0.01);
      b.z_m = roundTo(b.z_m - lower, 0.01);
    }
  }
}

geometry::Vec3 drawLaunch(Draw& draw, const Model& m) {
  std::vector<std::size_t> columns;
  for (std::size_t i = 0; i < m.supports.size(); ++i) {
    if (m.supports[i].kind == SupportKind::Column) columns.push_back(i);
  }
  const double side = draw.chance(0.5) ? 1.0 : -1.0;
  double x = 0.0;
  double half_across = 0.5 * m.girder.deck_width_m;
  if (!columns.empty()) {
    const Support& s = m.supports[columns[static_cast<std::size_t>(
        draw.integer(0, static_cast<int>(columns.size()) - 1))]];
    x = s.x_m + draw.uniform(-1.0, 1.0) * (0.5 * s.width_m + 5.0);
    half_across = std::max(half_across, 0.5 * s.depth_m);
  } else {
    // Only abutments: beside one, as beside a pier. (Beside the span, a valley's floor may lie
    // 50 m under the girder: a take-off out of every sensor's reach of the structure.)
    const Support& s = draw.chance(0.5) ? m.supports.front() : m.supports.back();
    x = s.x_m + draw.uniform(-1.0, 1.0) * (0.5 * s.width_m + 5.0);
    half_across = std::max(half_across, 0.5 * s.depth_m);
  }
  const double y = side * (half_across + draw.uniform(3.0, 10.0));
  x = roundTo(x, 0.1);
  return {x, roundTo(y, 0.1), m.groundZ(x)};
}

std::string num(double v) {
  std::string s = fmt::format("{:.3f}", v);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string faceList(const Inspection& in) {
  std::vector<std::string> faces;
  if (in.left) faces.push_back("left");
  if (in.right) faces.push_back("right");
  if (in.bottom) faces.push_back("bottom");
  if (in.top) faces.push_back("top");
  std::string out;
  for (const auto& f : faces) out += (out.empty() ? "" : ", ") + f;
  return out;
}

std::string writeYaml(std::uint64_t seed, const Drawn& d) {
  const Model& m = d.model;
  std::string y;
  y += fmt::format(
      "# A generated bridge: `bridgeinspect generate --seed {}` (docs/bridge-format.md,\n"
      "# \"Generated bridges\"). Drawn: {} span(s), main span {} m; ends: {} / {};\n"
      "# terrain: {} (relief scaled x{}); girder: {};\n# deck: {}.\n",
      seed, m.spanCount(), num(d.main_span_m),
      m.supports.front().kind == SupportKind::Abutment ? "abutment" : "column",
      m.supports.back().kind == SupportKind::Abutment ? "abutment" : "column",
      terrainName(d.terrain.kind), num(d.terrain.relief), d.girder_note, d.profile_note);
  y += fmt::format("format: model\nname: gen-{}\n\nsupports:\n", seed);
  for (std::size_t i = 0; i < m.supports.size(); ++i) {
    const Support& s = m.supports[i];
    const double h = m.girderBottomZ(s.x_m) - m.groundZ(s.x_m);
    y += fmt::format("  - {{kind: {}, x_m: {}, width_m: {}, depth_m: {}}}   # {}\n",
                     s.kind == SupportKind::Abutment ? "abutment" : "column", num(s.x_m),
                     num(s.width_m), num(s.depth_m),
                     s.kind == SupportKind::Abutment ? fmt::format("seat {:.2f} m above the ground", h)
                                                     : fmt::format("{:.1f} m tall", h));
  }
  const Girder& g = m.girder;
  y += "\ngirder:\n";
  const bool constant = !g.mid_span_depth_m &&
                        std::all_of(g.depth_at_supports_m.begin(), g.depth_at_supports_m.end(),
                                    [&](double v) { return v == g.depth_at_supports_m.front(); });
  if (constant) {
    y += fmt::format("  depth_m: {}\n", num(g.depth_at_supports_m.front()));
  } else {
    std::string list;
    for (const double v : g.depth_at_supports_m) list += (list.empty() ? "" : ", ") + num(v);
    y += fmt::format("  depth_at_supports_m: [{}]\n", list);
    if (g.mid_span_depth_m) y += fmt::format("  mid_span_depth_m: {}\n", num(*g.mid_span_depth_m));
    y += fmt::format("  haunch: {}\n", g.haunch == Haunch::Linear ? "linear" : "parabolic");
  }
  y += fmt::format("  bottom_width_m: {}\n  web_inclination_deg: {}\n  deck_width_m: {}\n"
                   "  deck_thickness_m: {}\n",
                   num(g.bottom_width_m), num(geometry::radToDeg(g.web_inclination_rad)),
                   num(g.deck_width_m), num(g.deck_thickness_m));
  y += fmt::format("\nprofile:\n  start_z_m: {}\n  grade_pct: {}\n", num(m.profile.start_z_m),
                   num(100.0 * m.profile.grade));
  if (m.profile.curve) {
    y += fmt::format("  vertical_curve: {{start_x_m: {}, length_m: {}, end_grade_pct: {}}}\n",
                     num(m.profile.curve->start_x_m), num(m.profile.curve->length_m),
                     num(100.0 * m.profile.curve->end_grade));
  }
  y += "\nterrain:\n";
  for (const auto& p : m.terrain) y += fmt::format("  - {{x_m: {}, z_m: {}}}\n", num(p.x_m), num(p.z_m));
  const Inspection& in = m.inspection;
  y += fmt::format("\ninspect:\n  faces: [{}]\n", faceList(in));
  if (d.per_kind_standoff) {
    y += fmt::format("  standoff_m: {{girder: {}, column: {}, bottom: {}, top: {}}}\n",
                     num(in.standoff.girder_m), num(in.standoff.column_m),
                     num(in.standoff.bottom_m), num(in.standoff.top_m));
  } else {
    y += fmt::format("  standoff_m: {}\n", num(in.standoff.girder_m));
  }
  y += fmt::format("  sweep_below_top_m: {}\n", num(in.sweep_below_top_m));
  const auto& l = *m.launch;
  const bool piers = std::any_of(m.supports.begin(), m.supports.end(),
                                 [](const Support& s) { return s.kind == SupportKind::Column; });
  y += fmt::format("\n# On the ground beside {}, clear of the deck.\nlaunch: {{x_m: {}, y_m: {}, z_m: {}}}\n",
                   piers ? "a pier" : "an abutment", num(l.x()), num(l.y()), num(l.z()));
  return y;
}

}  // namespace

GeneratedBridge generateBridge(std::uint64_t seed) {
  Draw draw(seed);
  Drawn d;
  drawSupports(draw, d);
  drawGirder(draw, d);
  drawInspection(draw, d);
  const double length = d.model.girderEndX() - d.model.girderStartX();
  drawProfile(draw, d, length);
  Ground ground;
  ground.m = &d.model;
  ground.shape = drawTerrain(draw, d.model);
  // Elevations: the lowest ground lands somewhere between the datum and 300 m above it.
  const double datum = roundTo(draw.uniform(0.0, 300.0), 0.01);
  d.model.profile.start_z_m = 0.0;
  if (!placeTerrain(draw, d, ground)) {
    throw std::logic_error(fmt::format("generate: seed {}: no terrain keeps the piers 6-60 m tall", seed));
  }
  d.model.terrain = sampleTerrain(d.model, ground);
  double lowest = d.model.terrain.front().z_m;
  for (const auto& p : d.model.terrain) lowest = std::min(lowest, p.z_m);
  const double shift = roundTo(datum - lowest, 0.01);
  d.model.profile.start_z_m = shift;
  for (auto& p : d.model.terrain) p.z_m = roundTo(p.z_m + shift, 0.01);
  clampTerrain(d.model, d.model.terrain);
  for (auto& s : d.model.supports) s.ground_z_m = d.model.groundZ(s.x_m);
  d.model.launch = drawLaunch(draw, d.model);

  GeneratedBridge out;
  out.name = fmt::format("gen-{}", seed);
  out.yaml = writeYaml(seed, d);
  // The generator's promise is a file the format accepts: hold it to that here, so a draw
  // that breaks it is a bug reported with its seed, never a bad file handed on.
  try {
    (void)parseBridge(out.yaml, out.name + ".yaml");
  } catch (const InputError& error) {
    throw std::logic_error(fmt::format("generate: seed {} drew an invalid bridge: {}", seed,
                                       error.what()));
  }
  return out;
}

}  // namespace bi::bridge
