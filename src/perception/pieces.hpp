#pragma once
// Pre-segmentation of a scan into straight pieces of consecutive returns: an adaptive
// breakpoint detector (Borges & Aldon: a jump larger than a surface seen at a grazing angle
// could produce is a break), then an iterative end-point split of each run until every return
// lies within a band of its piece's chord. Each piece carries its moments, so its TLS line
// costs nothing more. The pieces only seed the line search (hough.hpp): a surface split by an
// occluder gives several pieces, and the search's refits over the whole scan join them again.
// Buffers are sized on the first larger scan; split() then never allocates.

#include <array>
#include <vector>

#include "perception/line_fit.hpp"
#include "perception/scan_points.hpp"

namespace bi::perception {

struct ScanPiece {
  int first = 0;  // return indices, inclusive
  int last = 0;
  LineMoments moments;
  // Every return lies within the splitter's band of the chord between the piece's ends; false
  // only when a pathological scan exhausted the split's work budget (see split()).
  bool bounded = true;
  int count() const { return last - first + 1; }
};

class PieceSplitter {
 public:
  // `band_m`: the chord distance above which a run is split (the noise allowance as well).
  explicit PieceSplitter(double band_m) : band_m_(band_m) {}

  // Replaces the pieces with those of `points` (every return in exactly one piece). The split
  // visits at most a few dozen returns per return (a real scan needs a handful): beyond that
  // budget the remaining runs stay whole and unbounded, so no input can make it quadratic.
  void split(const ScanPoints& points);

  const std::vector<ScanPiece>& pieces() const { return pieces_; }
  // Every return of a piece lies within this of the chord between its first and last returns.
  double band() const { return band_m_; }

 private:
  void splitRun(const ScanPoints& points, int first, int last);

  double band_m_;
  long budget_ = 0;  // returns the split may still visit in this scan
  static constexpr int kCachedRays = 8;
  double factor_increment_ = -1.0;
  std::array<double, kCachedRays + 1> factor_{};
  std::vector<ScanPiece> pieces_;
  struct Range {
    int first;
    int last;
  };
  std::vector<Range> stack_;
};

}  // namespace bi::perception
