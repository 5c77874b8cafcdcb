#pragma once
// Where the camera looks on a girder's web. A web that fits in the frame's height at the
// standoff is framed in the middle. A deeper one — VTTI's haunches reach 7.5 m over its piers,
// against the 4.7 m a GoPro's 55° vertical field of view spans at 4.5 m — is imaged in two
// alternating aims, one framing its top, one its bottom: the drone moves along the web at
// 0.5 m/s while a point on it stays in the frame's width for about 17 s, so a few seconds on
// each aim images every point in both. One sweep then covers the whole depth; a second sweep
// band would double the flight.

namespace bi::autonomy {

struct WebAimConfig {
  double vertical_fov_rad = 0.9638;  // the inspection camera's (GoPro Hero7, linear 16:9: 55.2°)
  double margin_rad = 0.05;          // kept between an edge and the frame's border (≈ 3°)
  double dwell_s = 2.0;              // on each aim before turning to the other
  double max_tilt_rad = 0.5;         // beyond it the web is too oblique to image anyway
};

// The camera's pitch above the horizon (rad) for a web whose top and bottom edges are `top_m`
// and `bottom_m` above the camera (top > bottom) at `standoff_m`, at time `t_s`. NaN when the
// inputs are not finite or do not describe a web in front of the camera.
double webAimPitch(double top_m, double bottom_m, double standoff_m, double t_s,
                   const WebAimConfig& config = {});

// Whether a web between those edges needs the two alternating aims.
bool webNeedsTwoAims(double top_m, double bottom_m, double standoff_m,
                     const WebAimConfig& config = {});

}  // namespace bi::autonomy
