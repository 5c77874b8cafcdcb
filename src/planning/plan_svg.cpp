#include "planning/plan_svg.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include <fmt/core.h>

namespace bi::planning {
namespace {

using geometry::Vec2;
using geometry::Vec3;

constexpr double kWidthPx = 1200.0;
constexpr double kMarginPx = 40.0;

std::string escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// One view: a projection of world points to the drawing plane and a frame on the page.
struct View {
  std::function<Vec2(const Vec3&)> project;  // world → (horizontal, vertical-up) metres
  double min_h = 0.0, min_v = 0.0, scale_h = 1.0, scale_v = 1.0;
  double top_px = 0.0, height_px = 0.0;

  Vec2 page(const Vec3& p) const {
    const Vec2 q = project(p);
    return {kMarginPx + (q.x() - min_h) * scale_h,
            top_px + height_px - kMarginPx - (q.y() - min_v) * scale_v};
  }
};

View makeView(std::function<Vec2(const Vec3&)> project, const std::vector<Vec3>& points,
              double top_px) {
  View view;
  view.project = std::move(project);
  double max_h = -1e300, max_v = -1e300;
  view.min_h = view.min_v = 1e300;
  for (const auto& p : points) {
    if (!p.allFinite()) continue;
    const Vec2 q = view.project(p);
    view.min_h = std::min(view.min_h, q.x());
    view.min_v = std::min(view.min_v, q.y());
    max_h = std::max(max_h, q.x());
    max_v = std::max(max_v, q.y());
  }
  if (view.min_h > max_h) view.min_h = max_h = view.min_v = max_v = 0.0;
  const double range_h = std::max(max_h - view.min_h, 1.0);
  const double range_v = std::max(max_v - view.min_v, 1.0);
  view.scale_h = (kWidthPx - 2.0 * kMarginPx) / range_h;
  // A long low bridge at true scale is a line: stretch the vertical so the drawing is at least
  // a fifth as tall as it is wide, and say so on the picture.
  view.scale_v = std::max(view.scale_h, 0.2 * (kWidthPx - 2.0 * kMarginPx) / range_v);
  view.scale_v = std::min(view.scale_v, 10.0 * view.scale_h);
  view.top_px = top_px;
  view.height_px = range_v * view.scale_v + 2.0 * kMarginPx + 20.0;
  return view;
}

std::string polyline(const View& view, const std::vector<Vec3>& points) {
  std::string out;
  for (const auto& p : points) {
    const Vec2 q = view.page(p);
    out += fmt::format("{:.1f},{:.1f} ", q.x(), q.y());
  }
  return out;
}

void drawView(std::string& svg, const View& view, const bridge::Surfaces& surfaces,
              const Plan& plan, const std::string& title,
              const std::function<bool(const bridge::Surface&)>& shown) {
  svg += fmt::format("<text x=\"{:.0f}\" y=\"{:.0f}\" font-size=\"14\">{}</text>\n", kMarginPx,
                     view.top_px + 18.0, escape(title));
  for (const auto& surface : surfaces.surfaces) {
    if (!shown(surface)) continue;
    svg += fmt::format(
        "<polygon points=\"{}\" fill=\"#f4f1ea\" stroke=\"#c0392b\" stroke-width=\"1\"/>\n",
        polyline(view, surface.polygon.vertices));
    const Vec2 c = view.page(surface.polygon.centroid());
    svg += fmt::format(
        "<text x=\"{:.1f}\" y=\"{:.1f}\" fill=\"#c0392b\" font-size=\"12\" "
        "text-anchor=\"middle\">{}</text>\n",
        c.x(), c.y(), escape(surface.id));
  }
  int order = 0;
  for (const auto& leg : plan.legs) {
    // The leg's path (a hop round the structure: every corner); plans written before legs
    // carried one draw entry, corners, exit.
    std::vector<Vec3> points = leg.path;
    if (points.size() < 2) {
      points.assign({leg.entry.position});
      points.insert(points.end(), leg.waypoints.begin(), leg.waypoints.end());
      points.push_back(leg.exit.position);
    }
    const char* style = leg.kind == LegKind::Inspect   ? "stroke=\"#1f5fbf\" stroke-width=\"2.5\""
                        : leg.kind == LegKind::Transit ? "stroke=\"#1f5fbf\" stroke-width=\"1.5\" "
                                                         "stroke-dasharray=\"6,4\""
                                                       : "stroke=\"#555\" stroke-width=\"1\" "
                                                         "stroke-dasharray=\"2,3\"";
    // The details a reader needs when a plan is dense (many lanes): a hover title per leg.
    std::string hover = fmt::format("{} {}{}, {:.1f} m", toString(leg.kind),
                                    leg.surface.empty() ? std::string("-") : leg.surface,
                                    leg.routine ? fmt::format(" {}", bridge::toString(*leg.routine))
                                                : std::string(),
                                    leg.length_m);
    if (leg.clearance_m) hover += fmt::format(", {:.2f} m from the structure", *leg.clearance_m);
    if (leg.slab_edges) {
      hover += fmt::format(", slab edges left {:.2f} m, right {:.2f} m", leg.slab_edges->left_m,
                           leg.slab_edges->right_m);
    }
    svg += fmt::format(
        "<polyline points=\"{}\" fill=\"none\" {} marker-end=\"url(#arrow)\"><title>{}</title>"
        "</polyline>\n",
        polyline(view, points), style, escape(hover));
    if (leg.inspect()) {
      const Vec2 mid = 0.5 * (view.page(leg.entry.position) + view.page(leg.exit.position));
      svg += fmt::format(
          "<text x=\"{:.1f}\" y=\"{:.1f}\" fill=\"#1f5fbf\" font-size=\"10\">{}.{}</text>\n",
          mid.x() + 4.0, mid.y() - 4.0, ++order,
          leg.routine ? std::string(bridge::toString(*leg.routine)) : std::string());
    }
  }
  for (const auto& surface : surfaces.surfaces) {
    if (!shown(surface)) continue;
    for (const auto& node : surface.nodes) {
      const Vec2 p = view.page(node.position);
      svg += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3.5\" fill=\"#27ae60\"/>\n",
                         p.x(), p.y());
      svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"9\">{}</text>\n",
                         p.x() + 4.0, p.y() + 11.0, node.id);
    }
  }
  const auto marker = [&](const std::optional<Vec3>& point, const char* colour, const char* what) {
    if (!point) return;
    const Vec2 p = view.page(*point);
    svg += fmt::format(
        "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"5\" fill=\"{}\"/><text x=\"{:.1f}\" "
        "y=\"{:.1f}\" font-size=\"10\">{}</text>\n",
        p.x(), p.y(), colour, p.x() + 6.0, p.y() - 6.0, what);
  };
  marker(plan.launch, "#000", "launch");
  marker(plan.landing, "#c0392b", "landing");
}

}  // namespace

std::string planSvg(const bridge::Surfaces& surfaces, const Plan& plan) {
  std::vector<Vec3> points;
  bool left = false, right = false, horizontal = false;
  for (const auto& surface : surfaces.surfaces) {
    points.insert(points.end(), surface.polygon.vertices.begin(), surface.polygon.vertices.end());
    for (const auto& node : surface.nodes) points.push_back(node.position);
    left |= surface.face == bridge::Face::Left;
    right |= surface.face == bridge::Face::Right;
    horizontal |= surface.face == bridge::Face::Bottom || surface.face == bridge::Face::Top;
  }
  for (const auto& leg : plan.legs) {
    points.push_back(leg.entry.position);
    points.push_back(leg.exit.position);
    points.insert(points.end(), leg.waypoints.begin(), leg.waypoints.end());
    points.insert(points.end(), leg.path.begin(), leg.path.end());
  }
  const View side = makeView([](const Vec3& p) { return Vec2(p.x(), p.z()); }, points, 0.0);
  const bool with_top = horizontal || (left && right);
  // Top view: seen from above with +y up the page, as a map of the bridge.
  const View top = makeView([](const Vec3& p) { return Vec2(p.x(), p.y()); }, points,
                            side.height_px);
  const double height = side.height_px + (with_top ? top.height_px : 0.0);

  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" "
      "viewBox=\"0 0 {:.0f} {:.0f}\" font-family=\"sans-serif\">\n"
      "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"6\" "
      "markerHeight=\"6\" orient=\"auto-start-reverse\"><path d=\"M 0 0 L 10 5 L 0 10 z\" "
      "fill=\"#1f5fbf\"/></marker></defs>\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
      kWidthPx, height, kWidthPx, height);
  const std::string summary = fmt::format(
      "{} — {} legs, {:.0f} m, {:.0f} s at {:g} m/s, {} ({}, {:.3g} s)", plan.bridge,
      plan.legs.size(), plan.length_m, plan.duration_s, plan.nominal_speed_mps,
      toString(plan.status), plan.solver, plan.solve_time_s);
  const double exaggeration = side.scale_v / side.scale_h;
  drawView(svg, side, surfaces, plan,
           "Side view (x along the bridge, z up" +
               (exaggeration > 1.01 ? fmt::format(", vertical ×{:.1f}", exaggeration)
                                    : std::string()) +
               "): " + summary,
           [&](const bridge::Surface& s) {
             return s.face == bridge::Face::Right || s.face == bridge::Face::Left || !with_top;
           });
  if (with_top) {
    drawView(svg, top, surfaces, plan, "Top view (x along the bridge, y to the left)",
             [](const bridge::Surface&) { return true; });
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace bi::planning
