#pragma once
// The library peers (built only with -DBI_BENCH_PEERS=ON): OpenCV's cv::HoughLinesPointSet with
// the same θ window and grid as ours, then a TLS refit on each line's inliers; PCL's RANSAC
// line model (SACMODEL_LINE), lines taken one after another with their inliers removed, each
// refitted the same way.

#include <memory>

#include "bench_common.hpp"

namespace bi::bench {

std::unique_ptr<LineMethod> makeOpenCvHough(const perception::LineSearch& search);
std::unique_ptr<LineMethod> makePclRansac(const perception::LineSearch& search);

}  // namespace bi::bench
