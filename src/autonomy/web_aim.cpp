#include "autonomy/web_aim.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bi::autonomy {
namespace {

bool usable(double top_m, double bottom_m, double standoff_m, const WebAimConfig& config) {
  return std::isfinite(top_m) && std::isfinite(bottom_m) && std::isfinite(standoff_m) &&
         standoff_m > 0.0 && top_m > bottom_m && config.vertical_fov_rad > 2.0 * config.margin_rad;
}

double halfFrame(const WebAimConfig& config) {
  return 0.5 * config.vertical_fov_rad - config.margin_rad;
}

// The angles (rad above the horizon) to the web's edges span more than the frame holds.
bool tooDeep(double top_rad, double bottom_rad, const WebAimConfig& config) {
  return top_rad - bottom_rad > 2.0 * halfFrame(config);
}

}  // namespace

bool webNeedsTwoAims(double top_m, double bottom_m, double standoff_m,
                     const WebAimConfig& config) {
  return usable(top_m, bottom_m, standoff_m, config) &&
         tooDeep(std::atan2(top_m, standoff_m), std::atan2(bottom_m, standoff_m), config);
}

double webAimPitch(double top_m, double bottom_m, double standoff_m, double t_s,
                   const WebAimConfig& config) {
  if (!usable(top_m, bottom_m, standoff_m, config) || !std::isfinite(t_s)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const double top = std::atan2(top_m, standoff_m);
  const double bottom = std::atan2(bottom_m, standoff_m);
  double pitch = 0.5 * (top + bottom);
  if (tooDeep(top, bottom, config)) {
    const bool top_turn =
        config.dwell_s <= 0.0 || static_cast<long long>(std::floor(t_s / config.dwell_s)) % 2 == 0;
    pitch = top_turn ? top - halfFrame(config) : bottom + halfFrame(config);
  }
  return std::clamp(pitch, -config.max_tilt_rad, config.max_tilt_rad);
}

}  // namespace bi::autonomy
