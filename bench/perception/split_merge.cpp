#include "split_merge.hpp"

#include <cmath>

namespace bi::bench {
namespace {

// laser_line_extraction's published defaults (README): min_split_dist 0.05 m, min_line_points
// 9 (we keep the common min_support for a fair count), max_line_gap 0.4 m, min_line_length
// 0.5 m, outlier_dist 0.05 m.
constexpr double kSplitDistance = 0.05;
constexpr double kMaxGap = 0.4;
constexpr double kMinLength = 0.5;

class SplitAndMerge final : public LineMethod {
 public:
  explicit SplitAndMerge(const perception::LineSearch& search) : search_(search) {}

  void extract(const perception::ScanPoints& points, perception::LineSet& out) override {
    out.count = 0;
    const int n = static_cast<int>(points.plane.size());
    ranges_.clear();
    // Groups of consecutive returns without a range gap.
    int start = 0;
    for (int i = 1; i <= n; ++i) {
      const bool gap = i == n || (points.plane[static_cast<std::size_t>(i)] -
                                  points.plane[static_cast<std::size_t>(i - 1)])
                                         .norm() > kMaxGap;
      if (gap) {
        split(points, start, i - 1);
        start = i;
      }
    }
    merge(points);
    for (const auto& [a, b] : ranges_) {
      if (b - a + 1 < search_.min_support) continue;
      members_.clear();
      for (int i = a; i <= b; ++i) members_.push_back(i);
      const double length = (points.plane[static_cast<std::size_t>(b)] -
                             points.plane[static_cast<std::size_t>(a)])
                                .norm();
      if (length < kMinLength) continue;
      addRefitSegment(points, members_.data(), static_cast<int>(members_.size()),
                      search_.normal_rad, search_, out);
    }
  }

 private:
  // Recursive split of returns a..b (inclusive) on the chord from a to b.
  void split(const perception::ScanPoints& points, int a, int b) {
    if (b - a + 1 < 2) return;
    const geometry::Vec2& pa = points.plane[static_cast<std::size_t>(a)];
    const geometry::Vec2& pb = points.plane[static_cast<std::size_t>(b)];
    const geometry::Vec2 chord = pb - pa;
    const double length = chord.norm();
    int worst = -1;
    double worst_distance = 0.0;
    if (length > 1e-9) {
      const geometry::Vec2 normal(-chord.y() / length, chord.x() / length);
      for (int i = a + 1; i < b; ++i) {
        const double d = std::abs(normal.dot(points.plane[static_cast<std::size_t>(i)] - pa));
        if (d > worst_distance) {
          worst_distance = d;
          worst = i;
        }
      }
    }
    if (worst >= 0 && worst_distance > kSplitDistance) {
      split(points, a, worst);
      split(points, worst, b);
      return;
    }
    ranges_.push_back({a, b});
  }

  // Merges neighbouring groups whose union still fits one line.
  void merge(const perception::ScanPoints& points) {
    std::size_t k = 0;
    while (k + 1 < ranges_.size()) {
      const int a = ranges_[k].first;
      const int b = ranges_[k + 1].second;
      if (ranges_[k + 1].first > ranges_[k].second + 1) {
        ++k;
        continue;
      }
      members_.clear();
      for (int i = a; i <= b; ++i) members_.push_back(i);
      const auto fit = perception::fitLineTls(points.plane.data(), members_.data(),
                                              static_cast<int>(members_.size()), 0.0);
      bool ok = fit.has_value();
      for (int i = a; ok && i <= b; ++i) {
        ok = std::abs(fit->line.signedDistance(points.plane[static_cast<std::size_t>(i)])) <=
             kSplitDistance;
      }
      if (ok) {
        ranges_[k].second = b;
        ranges_.erase(ranges_.begin() + static_cast<long>(k) + 1);
      } else {
        ++k;
      }
    }
  }

  perception::LineSearch search_;
  std::vector<std::pair<int, int>> ranges_;
  std::vector<int> members_;
};

}  // namespace

std::unique_ptr<LineMethod> makeSplitAndMerge(const perception::LineSearch& search) {
  return std::make_unique<SplitAndMerge>(search);
}

}  // namespace bi::bench
