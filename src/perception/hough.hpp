#pragma once
// Line extraction: a Hough transform over the returns of one scan (ρ ≥ 0, a θ window about
// the expected direction), peaks taken one at a time with their inliers removed from the
// accumulator (so a near-duplicate of a found line has no votes left), a total-least-squares
// refit on each line's inliers, and the inliers split into segments at gaps. Segments are
// ordered along the line, not by ray index, so a 360° scan's wrap-around never cuts a surface.
// All buffers are sized at construction or on the first larger scan; extract() then never
// allocates.

#include <cstdint>
#include <vector>

#include "perception/config.hpp"
#include "perception/line_fit.hpp"
#include "perception/scan_points.hpp"
#include "perception/types.hpp"

namespace bi::perception {

class LineExtractor {
 public:
  explicit LineExtractor(const LineSearch& search);

  // Finds up to search.max_lines segments among points.plane (replaces out's contents).
  void extract(const ScanPoints& points, LineSet& out);

  const LineSearch& search() const { return search_; }

 private:
  // Adds `delta` to the cells of the first `voters` points of voter_x_/voter_y_.
  void voteAll(int voters, int delta);
  // The accumulator cell of a ρ within a row: the row's dump cell (n_rho_) when out of range.
  std::uint16_t rhoBin(float rho) const {
    const float bin = rho * inv_rho_step_;
    return bin >= 0.0F && bin < static_cast<float>(n_rho_) ? static_cast<std::uint16_t>(bin)
                                                            : static_cast<std::uint16_t>(n_rho_);
  }
  // Sums of the unexplained returns within `band` of the line.
  LineMoments moments(const ScanPoints& points, const geometry::Line2& line, double band) const;
  int collect(const ScanPoints& points, const geometry::Line2& line, double band);
  void addSegments(const ScanPoints& points, const geometry::Line2& line, LineSet& out);
  void finishSegment(const ScanPoints& points, const int* members, int count,
                     double hint_theta, LineSet& out) const;

  LineSearch search_;
  int n_theta_ = 0;
  int n_rho_ = 0;
  int row_ = 1;  // accumulator row length: n_rho_ bins and a dump cell
  double theta_lo_ = 0.0;
  float inv_rho_step_ = 1.0F;
  std::vector<float> cos_;
  std::vector<float> sin_;
  std::vector<std::int16_t> acc_;
  std::vector<float> voter_x_;  // the returns that vote (a subsample of dense scans)
  std::vector<float> voter_y_;
  std::vector<std::uint16_t> voter_bin_;
  std::vector<std::uint8_t> used_;   // per return: already explained by a line
  std::vector<int> inliers_;         // return indices
  struct Ordered {
    double offset;
    int member;
  };
  std::vector<Ordered> order_;
  std::vector<int> piece_;
  struct Candidate {
    std::int16_t score;
    std::uint32_t index;
  };
  std::vector<Candidate> candidates_;  // sized to the accumulator: never grows
  std::vector<std::int16_t> pair_sums_;  // framed by a zero row above and below
  std::vector<std::uint8_t> peak_mask_;  // one row's local maxima
};

// Fills a segment's extents and edges from its inliers (exposed for the benchmark peers, which
// reuse it so that every method is scored on the same edge rule).
void describeSegment(const ScanPoints& points, const geometry::Line2& line, const int* members,
                     int count, double inlier_band_m, double corner_distance_m,
                     LineSegment& out);
// The same with a different corner allowance at the start end (see LineSearch).
void describeSegment(const ScanPoints& points, const geometry::Line2& line, const int* members,
                     int count, double inlier_band_m, double start_corner_distance_m,
                     double end_corner_distance_m, LineSegment& out);

// The offset axis of a line (see LineSegment::direction).
geometry::Vec2 offsetDirection(const geometry::Line2& line);

}  // namespace bi::perception
