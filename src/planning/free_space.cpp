#include "planning/free_space.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

#include "geometry/distance.hpp"

namespace bi::planning {
namespace {

using geometry::Vec3;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kFar = 1e10;
// Cell centres between the edges of axis-aligned structure: the vertical rays that tell
// inside from outside are moved off the centre by this fraction of a cell, so that they never
// pass exactly through an edge or vertex (which would count a crossing twice).
constexpr double kRayNudgeX = 0.7071e-4;
constexpr double kRayNudgeY = 0.3183e-4;
// The search keeps this much more than the rule asks at the cells it passes (and more on a
// second try), so that the path pulled tight between them still passes the exact check.
constexpr std::array<double, 2> kSearchMargins_m{0.1, 0.4};
// Coarse grid for the distance to the inspection surfaces (only compared with the LiDAR range).
constexpr double kCoarseCell_m = 6.0;
constexpr std::size_t kMaxCoarseCells = 200000;
// A distance not computed yet (both grids hold distances, never negative).
constexpr float kUnknown = -1.0f;

struct Neighbour {
  int di, dj, dk;
  double length;  // in cells
};

const std::array<Neighbour, 26>& neighbours() {
  static const std::array<Neighbour, 26> table = [] {
    std::array<Neighbour, 26> t{};
    std::size_t n = 0;
    for (int dk = -1; dk <= 1; ++dk) {
      for (int dj = -1; dj <= 1; ++dj) {
        for (int di = -1; di <= 1; ++di) {
          if (di == 0 && dj == 0 && dk == 0) continue;
          t[n++] = {di, dj, dk, std::sqrt(double(di * di + dj * dj + dk * dk))};
        }
      }
    }
    return t;
  }();
  return table;
}

double pathLength(const std::vector<Vec3>& points) {
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) length += (points[i + 1] - points[i]).norm();
  return length;
}

}  // namespace

FreeSpace::FreeSpace(const bridge::Solids& solids, const StructureView& view,
                     const std::vector<Vec3>& points, FreeSpaceSettings settings)
    : view_(view), settings_(settings) {
  if (!(settings_.cell_m > 0.0) || settings_.max_cells == 0) {
    throw std::invalid_argument("FreeSpace: the cell size and the cell budget must be positive");
  }
  const auto& rules = view.rules();
  // Without a clearance rule the grid still keeps a cell from the solids, so that no step
  // between two cell centres can pass through a thin slab (a deck) unseen.
  clearance_m_ = std::max({rules.hop_clearance_m, rules.support_clearance_m, 0.0});

  geometry::Aabb box;
  const auto& mesh = solids.mesh;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const std::uint32_t tag = t < mesh.tags.size() ? mesh.tags[t] : 0;
    if (tag < solids.parts.size() && solids.parts[tag].kind == bridge::SolidKind::Terrain) continue;
    const auto& tri = mesh.triangles[t];
    box.extend(mesh.vertices[tri.a]);
    box.extend(mesh.vertices[tri.b]);
    box.extend(mesh.vertices[tri.c]);
  }
  for (const Vec3& p : points) box.extend(p);
  if (!(box.min.array() <= box.max.array()).all()) {
    throw std::invalid_argument("FreeSpace: nothing to plan around (no structure, no points)");
  }
  const Vec3 margin = Vec3::Constant(settings_.margin_m);
  const Vec3 low = box.min - margin;
  const Vec3 size = box.max + margin - low;
  h_ = settings_.cell_m;
  const double volume = size.x() * size.y() * size.z();
  h_ = std::max(h_, std::cbrt(volume / static_cast<double>(settings_.max_cells)));
  for (;;) {
    nx_ = std::max(1, static_cast<int>(std::ceil(size.x() / h_)));
    ny_ = std::max(1, static_cast<int>(std::ceil(size.y() / h_)));
    nz_ = std::max(1, static_cast<int>(std::ceil(size.z() / h_)));
    if (static_cast<std::size_t>(nx_) * ny_ * nz_ <= settings_.max_cells) break;
    h_ *= 1.02;
  }
  clearance_m_ = std::max(clearance_m_, h_);
  // The most a search asks of a cell, and a little more.
  band_ = clearance_m_ + kSearchMargins_m.back() + 0.05;
  origin_ = low;
  const std::size_t n = static_cast<std::size_t>(nx_) * ny_ * nz_;
  inside_.assign(n, 0);
  exact_.assign(n, kUnknown);
  markInside(solids);
  surfaceRange();
  g_.assign(n, 0.0f);
  flown_.assign(n, 0.0f);
  parent_.assign(n, -1);
  stamp_.assign(n, 0);
}

FreeSpace::Cell FreeSpace::cellOf(std::size_t index) const {
  Cell c;
  c.i = static_cast<int>(index % static_cast<std::size_t>(nx_));
  const std::size_t rest = index / static_cast<std::size_t>(nx_);
  c.j = static_cast<int>(rest % static_cast<std::size_t>(ny_));
  c.k = static_cast<int>(rest / static_cast<std::size_t>(ny_));
  return c;
}

Vec3 FreeSpace::centre(const Cell& c) const {
  return origin_ + h_ * Vec3(c.i + 0.5, c.j + 0.5, c.k + 0.5);
}

Vec3 FreeSpace::centre(std::size_t index) const { return centre(cellOf(index)); }

// Inside or outside: along a vertical line through each column of cells, the crossings with
// each part's closed surface alternate between entering and leaving it.
void FreeSpace::markInside(const bridge::Solids& solids) {
  struct Crossing {
    std::uint32_t column;
    float z;
    std::uint32_t part;
  };
  std::vector<Crossing> crossings;
  const auto& mesh = solids.mesh;
  const double nudge_x = kRayNudgeX * h_;
  const double nudge_y = kRayNudgeY * h_;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3& a = mesh.vertices[tri.a];
    const Vec3& b = mesh.vertices[tri.b];
    const Vec3& c = mesh.vertices[tri.c];
    const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (std::abs(det) < 1e-12) continue;  // vertical: a vertical line runs along it
    const std::uint32_t part = t < mesh.tags.size() ? mesh.tags[t] : 0;
    const double x0 = std::min({a.x(), b.x(), c.x()});
    const double x1 = std::max({a.x(), b.x(), c.x()});
    const double y0 = std::min({a.y(), b.y(), c.y()});
    const double y1 = std::max({a.y(), b.y(), c.y()});
    const int i0 = std::max(0, static_cast<int>(std::ceil((x0 - nudge_x - origin_.x()) / h_ - 0.5)));
    const int i1 = std::min(nx_ - 1, static_cast<int>(std::floor((x1 - nudge_x - origin_.x()) / h_ - 0.5)));
    const int j0 = std::max(0, static_cast<int>(std::ceil((y0 - nudge_y - origin_.y()) / h_ - 0.5)));
    const int j1 = std::min(ny_ - 1, static_cast<int>(std::floor((y1 - nudge_y - origin_.y()) / h_ - 0.5)));
    for (int j = j0; j <= j1; ++j) {
      const double y = origin_.y() + (j + 0.5) * h_ + nudge_y;
      for (int i = i0; i <= i1; ++i) {
        const double x = origin_.x() + (i + 0.5) * h_ + nudge_x;
        // Barycentric coordinates of (x, y) in the triangle's projection.
        const double l1 = ((x - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (y - a.y())) / det;
        const double l2 = ((b.x() - a.x()) * (y - a.y()) - (x - a.x()) * (b.y() - a.y())) / det;
        const double l0 = 1.0 - l1 - l2;
        if (l0 < 0.0 || l1 < 0.0 || l2 < 0.0) continue;
        const double z = l0 * a.z() + l1 * b.z() + l2 * c.z();
        crossings.push_back({static_cast<std::uint32_t>(j * nx_ + i), static_cast<float>(z), part});
      }
    }
  }
  std::sort(crossings.begin(), crossings.end(), [](const Crossing& x, const Crossing& y) {
    return x.column != y.column ? x.column < y.column : x.z < y.z;
  });
  std::vector<std::uint8_t> parity(solids.parts.size() + 1, 0);
  for (std::size_t at = 0; at < crossings.size();) {
    const std::uint32_t column = crossings[at].column;
    const int i = static_cast<int>(column % static_cast<std::uint32_t>(nx_));
    const int j = static_cast<int>(column / static_cast<std::uint32_t>(nx_));
    std::fill(parity.begin(), parity.end(), 0);
    int active = 0;
    int k = 0;
    for (; at < crossings.size() && crossings[at].column == column; ++at) {
      const double z = static_cast<double>(crossings[at].z);  // clang: -Wdouble-promotion
      for (; k < nz_ && origin_.z() + (k + 0.5) * h_ < z; ++k) {
        inside_[index(i, j, k)] = active > 0 ? 1 : 0;
      }
      const std::size_t part = std::min<std::size_t>(crossings[at].part, parity.size() - 1);
      parity[part] ^= 1;
      active += parity[part] ? 1 : -1;
    }
    // Past the last crossing the column is outside every closed part.
  }
}

void FreeSpace::surfaceRange() {
  const Vec3 size = h_ * Vec3(nx_, ny_, nz_);
  coarse_h_ = std::max(kCoarseCell_m,
                       std::cbrt(size.x() * size.y() * size.z() / double(kMaxCoarseCells)));
  cnx_ = std::max(1, static_cast<int>(std::ceil(size.x() / coarse_h_)));
  cny_ = std::max(1, static_cast<int>(std::ceil(size.y() / coarse_h_)));
  cnz_ = std::max(1, static_cast<int>(std::ceil(size.z() / coarse_h_)));
  coarse_origin_ = origin_;
  surface_distance_.assign(static_cast<std::size_t>(cnx_) * cny_ * cnz_, kUnknown);
  // Which coarse cell each fine cell's centre lies in, per axis (as coarseViewDistance finds it).
  const auto axis = [&](int n, int axis_index, int coarse_n, std::vector<int>& table) {
    table.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      const double at = origin_[axis_index] + h_ * (i + 0.5);
      const double f = (at - coarse_origin_[axis_index]) / coarse_h_;
      table[static_cast<std::size_t>(i)] = std::clamp(static_cast<int>(f), 0, coarse_n - 1);
    }
  };
  axis(nx_, 0, cnx_, coarse_i_);
  axis(ny_, 1, cny_, coarse_j_);
  axis(nz_, 2, cnz_, coarse_k_);
}

// Computed when a search first asks (most of a bridge's box is never near a hop): the exact
// distance from the cell's centre to the nearest triangle, or the band where that is farther.
double FreeSpace::distance(std::size_t cell) const {
  float& value = exact_[cell];
  if (value < 0.0f) value = static_cast<float>(view_.clearanceWithin(centre(cell), band_));
  return static_cast<double>(value);
}

bool FreeSpace::clearOf(std::size_t cell, double need) const {
  return !inside_[cell] && distance(cell) >= need;
}

bool FreeSpace::pointClear(const Vec3& p, double need) const {
  const Vec3 f = (p - origin_) / h_ - Vec3::Constant(0.5);
  const int i0 = static_cast<int>(std::floor(f.x()));
  const int j0 = static_cast<int>(std::floor(f.y()));
  const int k0 = static_cast<int>(std::floor(f.z()));
  if (!inGrid(i0, j0, k0) || !inGrid(i0 + 1, j0 + 1, k0 + 1)) return false;
  const Vec3 t = f - Vec3(i0, j0, k0);
  double sum = 0.0;
  for (int c = 0; c < 8; ++c) {
    const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    const std::size_t cell = index(i0 + di, j0 + dj, k0 + dk);
    if (inside_[cell]) return false;
    sum += (di ? t.x() : 1.0 - t.x()) * (dj ? t.y() : 1.0 - t.y()) * (dk ? t.z() : 1.0 - t.z()) *
           distance(cell);
  }
  return sum >= need;
}

// The distance to the structure in view at p's coarse cell (its centre's), computed when first
// asked.
double FreeSpace::coarseViewDistance(const Vec3& p) const {
  const Vec3 f = (p - coarse_origin_) / coarse_h_;
  const int i = std::clamp(static_cast<int>(f.x()), 0, cnx_ - 1);
  const int j = std::clamp(static_cast<int>(f.y()), 0, cny_ - 1);
  const int k = std::clamp(static_cast<int>(f.z()), 0, cnz_ - 1);
  return coarseValue((static_cast<std::size_t>(k) * cny_ + j) * cnx_ + i);
}

double FreeSpace::coarseValue(std::size_t coarse) const {
  float& value = surface_distance_[coarse];
  if (value < 0.0f) {
    const auto i = static_cast<int>(coarse % static_cast<std::size_t>(cnx_));
    const auto j = static_cast<int>((coarse / static_cast<std::size_t>(cnx_)) % static_cast<std::size_t>(cny_));
    const auto k = static_cast<int>(coarse / (static_cast<std::size_t>(cnx_) * static_cast<std::size_t>(cny_)));
    const double d = view_.distanceInView(coarse_origin_ + coarse_h_ * Vec3(i + 0.5, j + 0.5, k + 0.5));
    value = static_cast<float>(std::isfinite(d) ? d : kFar);
  }
  return static_cast<double>(value);
}

double FreeSpace::viewFactorAt(double d) const {
  const double half = 0.5 * view_.rules().lidar_range_m;
  return 1.0 + settings_.view_weight * std::clamp((d - half) / half, 0.0, 1.0);
}

// Surely out of range: farther than the range by more than the coarse cell's half diagonal.
bool FreeSpace::outOfRangeAt(double d) const {
  return d - 0.5 * std::sqrt(3.0) * coarse_h_ > view_.rules().lidar_range_m;
}

double FreeSpace::viewFactor(const Vec3& p) const { return viewFactorAt(coarseViewDistance(p)); }

bool FreeSpace::outOfRange(const Vec3& p) const { return outOfRangeAt(coarseViewDistance(p)); }

double FreeSpace::need(const Ends& ends, double flown, const Vec3& p) const {
  return needAt(ends, flown, (p - ends.to).norm());
}

double FreeSpace::needAt(const Ends& ends, double flown, double to_go) const {
  return std::min({clearance_m_, ends.from_clearance + kClearanceGrowth * flown,
                   ends.to_clearance + kClearanceGrowth * to_go}) +
         ends.margin;
}

std::optional<std::vector<Vec3>> FreeSpace::search(const Ends& ends, double bound,
                                                   std::size_t& expanded,
                                                   NoPathReason& reason) const {
  const auto cellIndexOf = [&](const Vec3& p, Cell& c) {
    const Vec3 f = (p - origin_) / h_;
    c = {static_cast<int>(std::floor(f.x())), static_cast<int>(std::floor(f.y())),
         static_cast<int>(std::floor(f.z()))};
    return inGrid(c.i, c.j, c.k);
  };
  Cell from_cell, to_cell;
  if (!cellIndexOf(ends.from, from_cell) || !cellIndexOf(ends.to, to_cell)) {
    reason = NoPathReason::OutsideGrid;
    return std::nullopt;
  }
  if (++search_id_ == 0) {  // the stamps wrapped: forget every earlier search
    std::fill(stamp_.begin(), stamp_.end(), 0);
    search_id_ = 1;
  }
  const double reach = std::sqrt(3.0) * h_ * 1.0001;
  // (f, cell), ties by the lower index; g as stored when pushed: an entry whose cell has been
  // reached cheaper since is stale (compared as stored, so rounding never drops a live one).
  struct Entry {
    double f;
    std::size_t cell;
    float g;
    bool operator>(const Entry& other) const {
      return f != other.f ? f > other.f : cell > other.cell;
    }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const auto heuristic = [&](const Vec3& p) { return (p - ends.to).norm(); };
  // Cells next to an end: the first and last steps are straight lines to or from them.
  bool any_start = false;
  for (int dk = -1; dk <= 1; ++dk) {
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        const Cell c{from_cell.i + di, from_cell.j + dj, from_cell.k + dk};
        if (!inGrid(c.i, c.j, c.k)) continue;
        const Vec3 p = centre(c);
        const double step = (p - ends.from).norm();
        if (step > reach) continue;
        const std::size_t cell = index(c.i, c.j, c.k);
        if (!clearOf(cell, need(ends, step, p))) continue;
        const double g = step * viewFactor(p);
        if (stamp_[cell] == search_id_ && static_cast<double>(g_[cell]) <= g) continue;
        stamp_[cell] = search_id_;
        g_[cell] = static_cast<float>(g);
        flown_[cell] = static_cast<float>(step);
        parent_[cell] = -1;
        open.push({g + heuristic(p), cell, g_[cell]});
        any_start = true;
      }
    }
  }
  if (!any_start) {
    reason = NoPathReason::EndBlocked;
    return std::nullopt;
  }
  double best_goal = kInfinity;
  std::int64_t goal_parent = -1;
  const auto& steps = neighbours();
  while (!open.empty()) {
    const Entry top = open.top();
    open.pop();
    if (top.f >= best_goal) break;
    const std::size_t cell = top.cell;
    if (top.g > g_[cell]) continue;  // a stale entry: reached cheaper since
    const double g = static_cast<double>(g_[cell]);
    const double flown = static_cast<double>(flown_[cell]);
    const Vec3 p = centre(cell);
    ++expanded;
    if ((p - ends.to).norm() <= reach) {
      const double total = g + (ends.to - p).norm() * viewFactor(ends.to);
      if (total < best_goal) {
        best_goal = total;
        goal_parent = static_cast<std::int64_t>(cell);
      }
    }
    const Cell c = cellOf(cell);
    for (const Neighbour& step : steps) {
      const int i = c.i + step.di, j = c.j + step.dj, k = c.k + step.dk;
      if (!inGrid(i, j, k)) continue;
      const std::size_t next = index(i, j, k);
      const Vec3 q = p + h_ * Vec3(step.di, step.dj, step.dk);
      const double length = step.length * h_;
      const double nflown = flown + length;
      const double to_go = heuristic(q);
      if (nflown + to_go > bound) continue;
      const double view = coarseValue(coarseIndex(i, j, k));
      const double ng = g + length * viewFactorAt(view);
      if (stamp_[next] == search_id_ && static_cast<double>(g_[next]) <= ng) continue;
      if (outOfRangeAt(view) || !clearOf(next, needAt(ends, nflown, to_go))) continue;
      stamp_[next] = search_id_;
      g_[next] = static_cast<float>(ng);
      flown_[next] = static_cast<float>(nflown);
      parent_[next] = static_cast<std::int32_t>(cell);
      open.push({ng + to_go, next, g_[next]});
    }
  }
  if (goal_parent < 0) {
    reason = NoPathReason::NoPath;
    return std::nullopt;
  }
  std::vector<Vec3> path{ends.to};
  for (std::int64_t at = goal_parent; at >= 0; at = parent_[static_cast<std::size_t>(at)]) {
    path.push_back(centre(static_cast<std::size_t>(at)));
  }
  path.push_back(ends.from);
  std::reverse(path.begin(), path.end());
  return path;
}

bool FreeSpace::segmentClear(const Ends& ends, const Vec3& a, const Vec3& b, double flown) const {
  const double length = (b - a).norm();
  const int samples = std::max(1, static_cast<int>(std::ceil(length / (0.5 * h_))));
  for (int s = 1; s <= samples; ++s) {
    const double t = length * s / samples;
    const Vec3 p = a + (b - a) * (static_cast<double>(s) / samples);
    if (outOfRange(p) || !pointClear(p, need(ends, flown + t, p))) return false;
  }
  return true;
}

// String pulling: from each corner, the farthest later point of the path that a straight
// line reaches while keeping the rule (checked on the grid); the exact check follows.
std::vector<Vec3> FreeSpace::pullTight(const Ends& ends, const std::vector<Vec3>& path) const {
  std::vector<Vec3> tight{path.front()};
  const std::size_t last = path.size() - 1;
  double flown = 0.0;
  for (std::size_t i = 0; i < last;) {
    std::size_t j = last;
    while (j > i + 1 && !segmentClear(ends, path[i], path[j], flown)) --j;
    flown += (path[j] - path[i]).norm();
    tight.push_back(path[j]);
    i = j;
  }
  return tight;
}

FreeSpaceResult FreeSpace::plan(const Vec3& from, const Vec3& to, double max_length_m) const {
  FreeSpaceResult result;
  Ends ends{from, to, view_.clearance(from), view_.clearance(to), 0.0};
  if (!std::isfinite(ends.from_clearance)) ends.from_clearance = clearance_m_;
  if (!std::isfinite(ends.to_clearance)) ends.to_clearance = clearance_m_;
  // The cells' path is longer than the line pulled tight through them (a 26-neighbour
  // lattice's detour is at most about 8 %): the search bounds the cells' path's length.
  const double bound = 1.1 * max_length_m + 2.0 * h_;
  for (const double margin : kSearchMargins_m) {
    ends.margin = margin;
    NoPathReason reason = NoPathReason::None;
    auto path = search(ends, bound, result.expanded, reason);
    if (!path) {
      result.reason = reason;
      return result;
    }
    std::vector<Vec3> tight = pullTight(ends, *path);
    const double length = pathLength(tight);
    if (length > max_length_m) {
      result.reason = NoPathReason::NoPath;
      return result;
    }
    if (const auto loss = view_.checkHop(tight)) {
      result.reason = NoPathReason::RuleFailed;
      result.loss = loss;
      continue;
    }
    result.hop = FreeSpaceHop{std::move(tight), length};
    result.reason = NoPathReason::None;
    result.loss.reset();
    return result;
  }
  return result;
}

}  // namespace bi::planning
