#include <pcl/ModelCoefficients.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include "peers.hpp"

namespace bi::bench {
namespace {

class PclRansac final : public LineMethod {
 public:
  explicit PclRansac(const perception::LineSearch& search)
      : search_(search), cloud_(new pcl::PointCloud<pcl::PointXYZ>) {
    segmentation_.setOptimizeCoefficients(false);  // we refit by TLS, as for every method
    segmentation_.setModelType(pcl::SACMODEL_LINE);
    segmentation_.setMethodType(pcl::SAC_RANSAC);
    segmentation_.setDistanceThreshold(search_.inlier_band_m);
    segmentation_.setMaxIterations(200);
  }

  void extract(const perception::ScanPoints& points, perception::LineSet& out) override {
    out.count = 0;
    const int n = static_cast<int>(points.plane.size());
    remaining_.clear();
    for (int i = 0; i < n; ++i) remaining_.push_back(i);
    for (int line_index = 0; line_index < search_.max_lines; ++line_index) {
      if (static_cast<int>(remaining_.size()) < search_.min_support) break;
      cloud_->clear();
      for (int i : remaining_) {
        const auto& p = points.plane[static_cast<std::size_t>(i)];
        cloud_->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0F));
      }
      segmentation_.setInputCloud(cloud_);
      pcl::PointIndices inliers;
      pcl::ModelCoefficients coefficients;
      segmentation_.segment(inliers, coefficients);
      if (static_cast<int>(inliers.indices.size()) < search_.min_support) break;
      members_.clear();
      for (int k : inliers.indices) members_.push_back(remaining_[static_cast<std::size_t>(k)]);
      const auto fit = perception::fitLineTls(points.plane.data(), members_.data(),
                                              static_cast<int>(members_.size()), search_.normal_rad);
      // Remove the inliers whatever happens next, so the next model is another line.
      keep_.clear();
      std::vector<std::uint8_t> taken(static_cast<std::size_t>(n), 0);
      for (int m : members_) taken[static_cast<std::size_t>(m)] = 1;
      for (int i : remaining_) {
        if (taken[static_cast<std::size_t>(i)] == 0U) keep_.push_back(i);
      }
      remaining_.swap(keep_);
      if (!fit) continue;
      splitAndAdd(points, fit->line, members_, search_, scratch_, out);
    }
  }

 private:
  perception::LineSearch search_;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud_;
  pcl::SACSegmentation<pcl::PointXYZ> segmentation_;
  std::vector<int> remaining_;
  std::vector<int> keep_;
  std::vector<int> members_;
  std::vector<int> scratch_;
};

}  // namespace

std::unique_ptr<LineMethod> makePclRansac(const perception::LineSearch& search) {
  return std::make_unique<PclRansac>(search);
}

}  // namespace bi::bench
