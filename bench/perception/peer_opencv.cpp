#include <opencv2/imgproc.hpp>

#include "peers.hpp"

namespace bi::bench {
namespace {

class OpenCvHough final : public LineMethod {
 public:
  explicit OpenCvHough(const perception::LineSearch& search) : search_(search) {}

  void extract(const perception::ScanPoints& points, perception::LineSet& out) override {
    out.count = 0;
    const int n = static_cast<int>(points.plane.size());
    if (n < search_.min_support) return;
    cloud_.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      cloud_[static_cast<std::size_t>(i)] = cv::Point2f(static_cast<float>(points.plane[static_cast<std::size_t>(i)].x()),
                                                        static_cast<float>(points.plane[static_cast<std::size_t>(i)].y()));
    }
    found_.clear();
    // Same window and grid as ours: θ in normal ± window, ρ in [0, max range].
    cv::HoughLinesPointSet(cloud_, found_, search_.max_lines * 4, search_.min_support - 1, 0.0,
                           search_.roi.max_range_m + 1.0, search_.rho_step_m,
                           search_.normal_rad - search_.window_rad,
                           search_.normal_rad + search_.window_rad, search_.theta_step_rad);
    used_.assign(static_cast<std::size_t>(n), 0);
    for (const cv::Vec3d& l : found_) {
      if (out.count >= search_.max_lines) break;
      geometry::Line2 line = perception::normalised(l[1], l[2]);
      // Refit on the inliers (the grid alone limits accuracy to a bin), skipping returns a
      // stronger line already explained (OpenCV returns near-duplicates of each peak).
      for (int pass = 0; pass < 2; ++pass) {
        members_.clear();
        const double band = pass == 0 ? search_.coarse_band_m : search_.inlier_band_m;
        for (int i = 0; i < n; ++i) {
          if (used_[static_cast<std::size_t>(i)] == 0U &&
              std::abs(line.signedDistance(points.plane[static_cast<std::size_t>(i)])) <= band) {
            members_.push_back(i);
          }
        }
        const auto fit = perception::fitLineTls(points.plane.data(), members_.data(),
                                                static_cast<int>(members_.size()), line.theta);
        if (!fit) break;
        line = fit->line;
      }
      if (static_cast<int>(members_.size()) < search_.min_support) continue;
      for (int m : members_) used_[static_cast<std::size_t>(m)] = 1;
      splitAndAdd(points, line, members_, search_, scratch_, out);
    }
  }

 private:
  perception::LineSearch search_;
  std::vector<cv::Point2f> cloud_;
  std::vector<cv::Vec3d> found_;
  std::vector<std::uint8_t> used_;
  std::vector<int> members_;
  std::vector<int> scratch_;
};

}  // namespace

std::unique_ptr<LineMethod> makeOpenCvHough(const perception::LineSearch& search) {
  return std::make_unique<OpenCvHough>(search);
}

}  // namespace bi::bench
