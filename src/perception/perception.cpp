#include "perception/perception.hpp"

#include <cmath>

#include "core/input_error.hpp"
#include "perception/classifier.hpp"
#include "perception/deskew.hpp"

namespace bi::perception {
namespace {

std::size_t slot(SurfaceKind kind, ScanRole role) {
  return 2 * static_cast<std::size_t>(kind) + static_cast<std::size_t>(role);
}

// The line the fix's heading comes from: the horizontal scan's when it sees the surface (girder,
// column), else the primary line (soffit, deck).
const LineSegment& headingLine(const SurfaceFix& fix) {
  if (fix.primary != ScanRole::kHorizontal && fix.secondary_seen) return fix.secondary_line;
  return fix.primary_line;
}

bool filtersHeading(SurfaceKind kind) {
  // The gyro's yaw says how the drone turned in the horizontal plane only: the soffit's and the
  // deck's tilt in the vertical plane is another angle.
  return kind == SurfaceKind::kGirder || kind == SurfaceKind::kColumn;
}

// When the scanner swept the middle of the line: the scan's stamp is its first sample's.
double sweptAt(const msg::LaserScan& scan, const LineSegment& line) {
  const double n = static_cast<double>(scan.ranges.size());
  if (!(scan.time_increment > 0.0) || !std::isfinite(scan.time_increment) || line.start_ray < 0 ||
      line.end_ray < 0 || n < 1.0) {
    return scan.stamp_s;
  }
  double middle = 0.5 * (line.start_ray + line.end_ray);
  if (line.end_ray < line.start_ray) middle = std::fmod(middle + 0.5 * n, n);  // across the seam
  return scan.stamp_s + middle * scan.time_increment;
}

void noteScanHeading(SurfaceFix& fix, const HeadingFilterConfig& config) {
  fix.heading_error_scan_rad = fix.heading_error_rad;
  fix.heading_filtered = false;
  fix.heading_sigma_rad = kNaN;
  if (fix.valid && fix.heading_valid) {
    fix.heading_sigma_rad = std::sqrt(headingVariance(headingLine(fix), config));
  }
}

}  // namespace

Perception::Perception(const PerceptionConfig& config)
    : Perception(config, config.heading_filter) {}

Perception::Perception(const PerceptionConfig& config, const HeadingFilterConfig& heading)
    : config_(config),
      horizontal_converter_(ScanRole::kHorizontal, config.horizontal_mount),
      vertical_converter_(ScanRole::kVertical, config.vertical_mount),
      cues_(config.cues),
      heading_filter_(heading) {
  config_.heading_filter = heading;  // config() says what runs
  const std::string problem = checkConfig(config_);  // the heading filter's settings too
  if (!problem.empty()) throw InputError({"perception config", 0, 0}, problem);
  for (int k = 0; k < kSurfaceKindCount; ++k) {
    const auto kind = static_cast<SurfaceKind>(k);
    for (ScanRole role : {ScanRole::kHorizontal, ScanRole::kVertical}) {
      extractors_[slot(kind, role)] = std::make_unique<LineExtractor>(search(kind, role));
    }
  }
  generic_ = std::make_unique<LineExtractor>(allLinesSearch());
}

const LineSearch& Perception::search(SurfaceKind kind, ScanRole role) const {
  const SurfaceExpectation& e = config_.expectation(kind);
  return role == e.primary ? e.primary_search : e.secondary_search;
}

LineExtractor& Perception::extractor(SurfaceKind kind, ScanRole role) {
  return *extractors_[slot(kind, role)];
}

const ScanPoints& Perception::convertScan(const msg::LaserScan& scan, SurfaceKind kind,
                                          ScanRole role, const msg::AttitudeHistory* attitude) {
  ScanConverter& converter =
      role == ScanRole::kHorizontal ? horizontal_converter_ : vertical_converter_;
  ScanPoints& points = role == ScanRole::kHorizontal ? horizontal_points_ : vertical_points_;
  ScanDeskew& deskew = role == ScanRole::kHorizontal ? horizontal_deskew_ : vertical_deskew_;
  deskew.restore(points);
  converter.convert(scan, search(kind, role).roi, points);
  const bool deskewed = attitude != nullptr && deskew.apply(scan, role, *attitude, points);
  if (role == ScanRole::kHorizontal) {
    horizontal_body_at_s_ =
        deskewed ? attitude->samples[static_cast<std::size_t>(attitude->count - 1)].stamp_s : kNaN;
  }
  scanResult(role).counts = points.counts;
  return points;
}

void Perception::runScan(const msg::LaserScan& scan, SurfaceKind kind, ScanRole role,
                         const msg::AttitudeHistory* attitude) {
  const ScanPoints& points = convertScan(scan, kind, role, attitude);
  extractor(kind, role).extract(points, scanResult(role).lines);
}

void Perception::classify(SurfaceKind kind, bool use_secondary) {
  const SurfaceExpectation& e = config_.expectation(kind);
  const ScanResult& primary =
      e.primary == ScanRole::kHorizontal ? result_.horizontal : result_.vertical;
  const ScanResult& secondary =
      e.primary == ScanRole::kHorizontal ? result_.vertical : result_.horizontal;
  SurfaceFix fix;
  fix.kind = kind;
  fix.primary = e.primary;
  if (primary.counts.returns < e.min_support) {
    fix.status = FixStatus::kNoPoints;
  } else {
    const PrimaryChoice choice = choosePrimarySurface(primary.lines, e);
    fix.status = choice.status;
    if (choice.index >= 0) {
      LineSegment line = primary.lines.lines[static_cast<std::size_t>(choice.index)];
      if (choice.open_start) {
        // The pieces below are the same surface (not a column below it): the fix's line
        // spans them all.
        line.start_offset_m = choice.chained_start_m;
        line.start = line.line.foot() + choice.chained_start_m * line.direction;
      }
      SurfaceFix::Continuation below;
      if (choice.continued) {
        below = splitContinued(
            e.primary == ScanRole::kHorizontal ? horizontal_points_ : vertical_points_, e, line);
      }
      const LineSegment* other = nullptr;
      if (use_secondary && e.use_secondary) {
        const int second = chooseSecondary(secondary.lines, e, line);
        if (second >= 0) other = &secondary.lines.lines[static_cast<std::size_t>(second)];
      }
      if ((choice.continued || choice.open_start) && use_secondary && e.use_secondary &&
          other == nullptr) {
        // A line this long is the surface on top of another, or a line with a hidden end is
        // the surface, only if the other scan sees the surface where the scanner is;
        // otherwise it could be any tall wall.
        fix.status = FixStatus::kAmbiguous;
        result_.fix = fix;
        return;
      }
      fix = makeFix(kind, e, line, other);
      if (choice.continued) {
        fix.continuation_below = below;
        // The lower end is the other surface's (the column's foot, the region's end).
        if (e.primary == ScanRole::kVertical) {
          fix.bottom = {};
        } else {
          fix.right = {};
          fix.centre = {};
        }
      }
    }
  }
  noteScanHeading(fix, heading_filter_.config());
  result_.fix = fix;
}

void Perception::resetHeading() {
  heading_filter_.reset();
  heading_held_back_ = false;
}

void Perception::filterHeading(const msg::SensorFrame& frame, SurfaceKind kind, bool fresh) {
  SurfaceFix& fix = result_.fix;
  const double yaw = frame.imu.yaw_integrated;
  yaw_history_.add(frame.stamp_s, yaw);
  if (!heading_filter_.config().enabled || !filtersHeading(kind) || !std::isfinite(yaw) ||
      !std::isfinite(frame.stamp_s)) {
    // No gyro, no filter: the scan's own heading stands.
    resetHeading();
    return;
  }
  if (fresh && fix.valid && fix.heading_valid) {
    const LineSegment& line = headingLine(fix);
    // A deskewed scan is in the body frame of its newest attitude sample; otherwise the line
    // is where the body was when the scanner swept it.
    const double swept = std::isfinite(horizontal_body_at_s_) ? horizontal_body_at_s_
                                                              : sweptAt(frame.horizontal, line);
    std::optional<double> yaw_then;
    if (frame.stamp_s - swept <= heading_filter_.config().max_scan_age_s) {
      yaw_then = yaw_history_.at(swept);
    }
    HeadingMeasurement m;
    m.stamp_s = frame.stamp_s;
    m.yaw_rad = yaw_then.value_or(yaw);
    m.heading_error_rad = fix.heading_error_scan_rad;
    m.variance_rad2 = headingVariance(line, heading_filter_.config());
    m.standoff_m = fix.standoff_m;
    m.start_offset_m = line.start_offset_m;
    m.end_offset_m = line.end_offset_m;
    result_.heading_update = heading_filter_.update(m);
    heading_held_back_ = result_.heading_update == HeadingUpdate::kGated;
  }
  if (heading_filter_.hasEstimate() &&
      !(frame.stamp_s - heading_filter_.lastStamp() <= heading_filter_.config().max_gap_s)) {
    resetHeading();  // too long without a scan of the face: it may have changed
  }
  if (!fix.valid || !fix.heading_valid) return;
  // The last scan disagreed with the estimate: an outlier, or the face really turned (the
  // next scan tells). Until then neither heading is trusted: a wrong heading is worse than
  // none, and the heading loop holds.
  if (heading_held_back_) {
    fix.heading_valid = false;
    return;
  }
  const std::optional<double> filtered = heading_filter_.headingError(yaw);
  if (!filtered) return;
  fix.heading_error_rad = *filtered;
  fix.heading_filtered = true;
  fix.heading_sigma_rad = heading_filter_.sigma();
}

const PerceptionResult& Perception::process(const msg::LaserScan& horizontal,
                                            const msg::LaserScan& vertical, SurfaceKind kind) {
  return processWith(horizontal, vertical, kind,
                     [this, kind](const ScanPoints& points, const LineSearch&, ScanRole role,
                                  LineSet& lines) { extractor(kind, role).extract(points, lines); });
}

const PerceptionResult& Perception::finishProcess(SurfaceKind kind) {
  classify(kind, true);
  resetHeading();
  result_.heading_update = HeadingUpdate::kNone;
  cues_.compute(horizontal_points_, result_.horizontal.lines, vertical_points_,
                result_.vertical.lines, result_.fix, kind, result_.cues);
  last_kind_ = kind;
  return result_;
}

const PerceptionResult& Perception::step(const msg::SensorFrame& frame, SurfaceKind kind) {
  const bool same_kind = last_kind_ && *last_kind_ == kind;
  // A scan processed again for a new kind is turned to the body of now, like a fresh one.
  if (frame.horizontal_fresh || !same_kind) {
    runScan(frame.horizontal, kind, ScanRole::kHorizontal, &frame.attitude);
  }
  if (frame.vertical_fresh || !same_kind) {
    runScan(frame.vertical, kind, ScanRole::kVertical, &frame.attitude);
  }
  classify(kind, true);
  result_.heading_update = HeadingUpdate::kNone;
  if (!same_kind) resetHeading();
  filterHeading(frame, kind, frame.horizontal_fresh || !same_kind);
  cues_.compute(horizontal_points_, result_.horizontal.lines, vertical_points_,
                result_.vertical.lines, result_.fix, kind, result_.cues);
  last_kind_ = kind;
  return result_;
}

const PerceptionResult& Perception::processSingle(const msg::LaserScan& scan,
                                                  std::optional<SurfaceKind> kind) {
  result_ = PerceptionResult{};
  last_kind_.reset();
  resetHeading();
  if (kind) {
    const SurfaceExpectation& e = config_.expectation(*kind);
    runScan(scan, *kind, e.primary);
    ScanResult& other = e.primary == ScanRole::kHorizontal ? result_.vertical : result_.horizontal;
    other = ScanResult{};
    classify(*kind, false);
    return result_;
  }
  horizontal_converter_.convert(scan, generic_->search().roi, horizontal_points_);
  result_.horizontal.counts = horizontal_points_.counts;
  generic_->extract(horizontal_points_, result_.horizontal.lines);
  SurfaceFix& fix = result_.fix;
  fix.primary = ScanRole::kHorizontal;
  fix.status = horizontal_points_.counts.returns < 2 ? FixStatus::kNoPoints : FixStatus::kNoSurface;
  const LineSegment* best = nullptr;
  for (const LineSegment& s : result_.horizontal.lines) {
    if (best == nullptr || s.support > best->support) best = &s;
  }
  if (best != nullptr) {
    fix.valid = true;
    fix.status = FixStatus::kValid;
    fix.support = best->support;
    fix.primary_line = *best;
    fix.standoff_m = best->line.rho;
    fix.heading_valid = true;
    fix.heading_error_rad = best->line.theta;
    noteScanHeading(fix, heading_filter_.config());
    fix.left = {best->end_edge_seen, best->end_edge_m};
    fix.right = {best->start_edge_seen, best->start_edge_m};
    if (fix.left.valid && fix.right.valid) {
      fix.centre = {true, 0.5 * (fix.left.offset_m + fix.right.offset_m)};
    }
  }
  return result_;
}

}  // namespace bi::perception
