#pragma once
// The perception step: both scans → filter (region of interest per routine) → Hough lines →
// classification against the expected surface → SurfaceFix and Cues. Everything it needs is
// allocated at construction or on the first, largest scans; step() then never allocates and
// never throws. step() also runs the temporal heading filter (heading_filter.hpp) for the
// girder and the column: its fix's heading_error_rad fuses the scans seen so far through the
// gyro's yaw; process() and processSingle() are single-shot and unfiltered.
//
//   bi::perception::Perception perception(bi::perception::defaultPerceptionConfig());
//   const auto& result = perception.step(frame, bi::perception::SurfaceKind::kGirder);
//   if (result.fix.valid) { ... result.fix.standoff_m, result.fix.top.offset_m ... }

#include <array>
#include <memory>
#include <optional>

#include "core/messages.hpp"
#include "perception/config.hpp"
#include "perception/cues.hpp"
#include "perception/deskew.hpp"
#include "perception/heading_filter.hpp"
#include "perception/hough.hpp"
#include "perception/scan_points.hpp"
#include "perception/types.hpp"

namespace bi::perception {

struct ScanResult {
  ScanCounts counts;
  LineSet lines;
};

struct PerceptionResult {
  SurfaceFix fix;
  Cues cues;
  ScanResult horizontal;
  ScanResult vertical;
  // What this step did to the heading filter (kNone: no fresh heading, or not filtered).
  HeadingUpdate heading_update = HeadingUpdate::kNone;
};

class Perception {
 public:
  // Throws bi::InputError when the configuration is unusable (see checkConfig,
  // checkHeadingFilterConfig). The heading filter runs with config.heading_filter...
  explicit Perception(const PerceptionConfig& config = defaultPerceptionConfig());
  // ... or with `heading` instead.
  Perception(const PerceptionConfig& config, const HeadingFilterConfig& heading);

  // One control period. A scan that is not fresh is not processed again: its lines from the
  // previous step (for the same kind) are reused. For the girder and the column the fix's
  // heading is the heading filter's when frame.imu.yaw_integrated is finite (fix.
  // heading_filtered; the scan's own value in heading_error_scan_rad): a fresh horizontal scan
  // updates it, and every step publishes it at the frame's yaw.
  const PerceptionResult& step(const msg::SensorFrame& frame, SurfaceKind kind);
  // Both scans are processed, unfiltered (the heading filter restarts at the next step()).
  const PerceptionResult& process(const msg::LaserScan& horizontal,
                                  const msg::LaserScan& vertical, SurfaceKind kind);
  // process() with another line method in place of ours (the benchmarks run their peers
  // through it, so that every method's full step does the same conversion, classification and
  // cues; process() itself is this with our LineExtractor). `find_lines(points, search, role,
  // lines)` fills `lines` (a LineSet) from the converted `points` of the scan of `role`, with
  // the kind's LineSearch for that scan. Allocates only if find_lines does.
  template <typename FindLines>
  const PerceptionResult& processWith(const msg::LaserScan& horizontal,
                                      const msg::LaserScan& vertical, SurfaceKind kind,
                                      FindLines&& find_lines);
  // One scan alone (the `lines` command): with a kind, the scan is that kind's primary scan
  // and the fix comes from it alone; without, it is read as a horizontal scan, lines are
  // searched in every direction and the fix is the best-supported line, unclassified.
  const PerceptionResult& processSingle(const msg::LaserScan& scan,
                                        std::optional<SurfaceKind> kind);

  const PerceptionResult& result() const { return result_; }
  const PerceptionConfig& config() const { return config_; }
  // Forgets the running means behind the jump cues and the heading filter's estimate (e.g.
  // after a routine switch).
  void resetCues() {
    cues_.reset();
    resetHeading();
  }
  const HeadingFilter& headingFilter() const { return heading_filter_; }

  // The points of the last processed scans (for tools and tests).
  const ScanPoints& horizontalPoints() const { return horizontal_points_; }
  const ScanPoints& verticalPoints() const { return vertical_points_; }

 private:
  const LineSearch& search(SurfaceKind kind, ScanRole role) const;
  LineExtractor& extractor(SurfaceKind kind, ScanRole role);
  // With an attitude stream the scan is deskewed (deskew.hpp) before its lines are sought.
  void runScan(const msg::LaserScan& scan, SurfaceKind kind, ScanRole role,
               const msg::AttitudeHistory* attitude = nullptr);
  // runScan's conversion (and deskew): the scan's points, its counts in the result.
  const ScanPoints& convertScan(const msg::LaserScan& scan, SurfaceKind kind, ScanRole role,
                                const msg::AttitudeHistory* attitude = nullptr);
  ScanResult& scanResult(ScanRole role) {
    return role == ScanRole::kHorizontal ? result_.horizontal : result_.vertical;
  }
  // process()'s end once both scans have their lines: classification, cues.
  const PerceptionResult& finishProcess(SurfaceKind kind);
  void classify(SurfaceKind kind, bool use_secondary);
  void resetHeading();
  void filterHeading(const msg::SensorFrame& frame, SurfaceKind kind, bool fresh);

  PerceptionConfig config_;
  ScanConverter horizontal_converter_;
  ScanConverter vertical_converter_;
  ScanPoints horizontal_points_;
  ScanPoints vertical_points_;
  ScanDeskew horizontal_deskew_;
  ScanDeskew vertical_deskew_;
  std::array<std::unique_ptr<LineExtractor>, 2 * kSurfaceKindCount> extractors_;
  std::unique_ptr<LineExtractor> generic_;
  CueTracker cues_;
  HeadingFilter heading_filter_;
  YawHistory yaw_history_;
  // When the horizontal scan's body frame was: its newest attitude sample when deskewed, NaN
  // when not (each ray is then in the body of its own instant).
  double horizontal_body_at_s_ = kNaN;
  bool heading_held_back_ = false;  // the last fresh scan was gated (filterHeading)
  PerceptionResult result_;
  std::optional<SurfaceKind> last_kind_;
};

template <typename FindLines>
const PerceptionResult& Perception::processWith(const msg::LaserScan& horizontal,
                                                const msg::LaserScan& vertical, SurfaceKind kind,
                                                FindLines&& find_lines) {
  for (ScanRole role : {ScanRole::kHorizontal, ScanRole::kVertical}) {
    const ScanPoints& points =
        convertScan(role == ScanRole::kHorizontal ? horizontal : vertical, kind, role);
    find_lines(points, search(kind, role), role, scanResult(role).lines);
  }
  return finishProcess(kind);
}

}  // namespace bi::perception
