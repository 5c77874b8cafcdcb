#pragma once
// Line extraction over the returns of one scan, lines with ρ ≥ 0 in a θ window about the
// expected direction. Seeds come first from the straight pieces of consecutive returns
// (pieces.hpp), largest first; then a Hough transform votes with the returns that no piece
// of enough support holds and no line explains (a surface broken up by clutter into small
// pieces), its peaks taken one at a time with their inliers removed from the accumulator (so a
// near-duplicate of a found line has no votes left). Every seed is refitted by total least
// squares on the returns of the whole scan within a band of it, and those inliers are split
// into segments at gaps. Segments are ordered along the line, not by ray index, so a 360°
// scan's wrap-around never cuts a surface. All buffers are sized at construction or on the
// first larger scan; extract() then never allocates.

#include <cstdint>
#include <vector>

#include "perception/config.hpp"
#include "perception/line_fit.hpp"
#include "perception/pieces.hpp"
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
  // Adds `delta` to the cells of the first `voters` points of voter_x_/voter_y_; with
  // `record`, lists the cells in touched_ (row by row); with `spans`, notes each row's first
  // and last voted bin in row_span_.
  void voteAll(int voters, int delta, bool record, bool spans);
  // Refits `line` (`passes` TLS refits, the first on the returns within `first_band`), then
  // adds its segments; true when a segment was added, and then its returns are explained.
  // `normal`: line.normal() (computed once by the caller, often from the fit it came from).
  bool tryLine(const ScanPoints& points, geometry::Line2 line, geometry::Vec2 normal,
               double first_band, int passes, LineSet& out);
  // The Hough search over the returns listed in voters_ (unexplained, in no seed piece).
  void houghSearch(const ScanPoints& points, LineSet& out);
  // The accumulator cell of a ρ within a row: the row's dump cell (n_rho_) when out of range.
  std::uint16_t rhoBin(float rho) const {
    const float bin = rho * inv_rho_step_;
    return bin >= 0.0F && bin < static_cast<float>(n_rho_) ? static_cast<std::uint16_t>(bin)
                                                            : static_cast<std::uint16_t>(n_rho_);
  }
  // Sums of the unexplained returns within `band` of the line.
  LineMoments moments(const ScanPoints& points, const geometry::Line2& line,
                      const geometry::Vec2& normal, double band) const;
  // The unexplained returns within `band` of the line (inliers_) and within `near_band` (near_);
  // returns the inliers' count.
  int collect(const ScanPoints& points, const geometry::Line2& line, const geometry::Vec2& normal,
              double band, double near_band);
  void addSegments(const ScanPoints& points, const geometry::Line2& line,
                   const geometry::Vec2& normal, LineSet& out);
  struct Ordered {
    double offset;
    int member;
  };
  // Refits the members (from `moments` when given: their sums) and adds the segment unless it
  // is a near-duplicate of one found before. `seed`, when given: the members' offsets along
  // `seed_dir` (the axis of the line they were collected by), monotone.
  void finishSegment(const ScanPoints& points, const int* members, int count,
                     double hint_theta, LineSet& out, const LineMoments* moments = nullptr,
                     const Ordered* seed = nullptr,
                     const geometry::Vec2& seed_dir = geometry::Vec2::UnitX()) const;

  LineSearch search_;
  geometry::Vec2 expected_normal_ = geometry::Vec2::UnitX();  // at search_.normal_rad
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
  PieceSplitter splitter_;
  struct Seed {
    int support;
    int piece;
  };
  std::vector<Seed> seeds_;
  std::vector<std::uint8_t> outside_;  // per piece: a straight one outside the θ window
  std::vector<int> voters_;          // return indices that vote in the Hough search
  std::vector<std::uint8_t> voted_;  // per return: it voted (so it un-votes when explained)
  std::vector<std::uint8_t> used_;   // per return: already explained by a line
  std::vector<int> piece_used_;      // per piece: its returns explained by a line
  struct Visit {
    int piece;
    int near;  // its returns in near_
  };
  std::vector<Visit> visits_;  // the pieces the last collect() found returns near the line in
  // Return indices, with room for every return: the first n_inliers_ / n_near_ are in use.
  std::vector<int> inliers_;  // within the inlier band of the line being tried
  std::vector<int> near_;     // within twice the band (explained once the line is taken)
  int n_inliers_ = 0;
  int n_near_ = 0;
  std::vector<Ordered> order_;
  std::vector<int> piece_;
  struct Span {
    int first;  // in piece_
    int count;
  };
  std::vector<Span> spans_;  // the pieces of a line between its gaps
  struct Candidate {
    std::int16_t score;
    std::uint32_t index;
  };
  // Sized to the accumulator (never grows) and written before it is read: left uninitialised,
  // since zeroing it was most of a Perception's construction (the generic search's accumulator
  // has 185k cells).
  std::vector<Candidate, UninitialisedAllocator<Candidate>> candidates_;
  std::vector<std::int16_t> pair_sums_;  // framed by a zero row above and below
  std::vector<std::uint8_t> peak_mask_;  // one row's local maxima
  struct RowSpan {
    std::uint16_t lo;  // lo > hi: no vote in the row's bins
    std::uint16_t hi;
  };
  std::vector<RowSpan> row_span_;  // per θ row, the dense search's voted bins
  std::vector<std::uint32_t> touched_;   // the cells the voters of a sparse search voted in
  std::vector<std::uint16_t> cell_mark_;  // per cell: the sparse search that last looked at it
  std::uint16_t mark_generation_ = 0;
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
