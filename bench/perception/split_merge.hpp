#pragma once
// Split-and-merge line extraction as laser_line_extraction (ROS) describes it, re-implemented
// here from that description for the comparison (no code copied): returns in scan order are
// split recursively where a point lies farther than `split_distance` from the chord of its
// group, split at range gaps, groups with too few points or too short are dropped, adjacent
// collinear groups are merged, and each line is refitted by least squares. Benchmark peer only.

#include <memory>

#include "bench_common.hpp"

namespace bi::bench {

std::unique_ptr<LineMethod> makeSplitAndMerge(const perception::LineSearch& search);

}  // namespace bi::bench
