#include "gtsp/shape_setup.hpp"

#include <cmath>

namespace bi::gtsp::detail {

std::string checkShapeOptions(const Instance& instance, const SolveOptions& options) {
  const int m = instance.clusterCount();
  if (std::isnan(options.time_limit_s)) return "time_limit_s is NaN";
  if (options.shape == TourShape::kCycle) {
    if (options.start_cluster || options.end_cluster)
      return "start_cluster/end_cluster need the open path shape (TourShape::kPath)";
    return {};
  }
  if (options.start_cluster && (*options.start_cluster < 0 || *options.start_cluster >= m))
    return "start_cluster " + std::to_string(*options.start_cluster) + " outside [0, " +
           std::to_string(m) + ")";
  if (options.end_cluster && (*options.end_cluster < 0 || *options.end_cluster >= m))
    return "end_cluster " + std::to_string(*options.end_cluster) + " outside [0, " +
           std::to_string(m) + ")";
  if (options.start_cluster && options.end_cluster && *options.start_cluster == *options.end_cluster &&
      m > 1)
    return "start_cluster and end_cluster are the same cluster but a path visits each cluster once";
  return {};
}

}  // namespace bi::gtsp::detail
