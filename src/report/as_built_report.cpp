#include "report/as_built_report.hpp"

#include <fmt/core.h>

#include <algorithm>

#include "report/svg_chart.hpp"

namespace bi::report {
namespace {

using nlohmann::json;

json supportJson(const bridge::Model& m, std::size_t i, double y) {
  const auto& s = m.supports[i];
  return {{"x_m", s.x_m},          {"y_m", y},
          {"width_m", s.width_m},  {"depth_m", s.depth_m},
          {"ground_z_m", s.ground_z_m}, {"soffit_z_m", m.girderBottomZ(s.x_m)}};
}

json deckJson(const bridge::Model& m) {
  json curve = nullptr;
  if (m.profile.curve) {
    curve = {{"start_x_m", m.profile.curve->start_x_m},
             {"length_m", m.profile.curve->length_m},
             {"end_grade_pct", 100.0 * m.profile.curve->end_grade}};
  }
  json mid = nullptr;
  if (m.girder.mid_span_depth_m) mid = *m.girder.mid_span_depth_m;
  return {{"start_z_m", m.profile.start_z_m},
          {"grade_pct", 100.0 * m.profile.grade},
          {"vertical_curve", curve},
          {"depth_at_supports_m", m.girder.depth_at_supports_m},
          {"mid_span_depth_m", mid},
          {"bottom_width_m", m.girder.bottom_width_m},
          {"deck_width_m", m.girder.deck_width_m}};
}

std::string row(const std::string& what, const std::string& quantity, double nominal,
                double built, int digits) {
  return fmt::format("<tr><td>{}</td><td>{}</td><td>{:.{}f}</td><td>{:.{}f}</td><td>{:+.{}f}</td></tr>\n",
                     escapeXml(what), escapeXml(quantity), nominal, digits, built, digits,
                     built - nominal, digits);
}

}  // namespace

json asBuiltJson(const sim::AsBuiltBridge& b) {
  json supports = json::array();
  for (std::size_t i = 0; i < b.model.supports.size(); ++i) {
    const bool column = b.model.supports[i].kind == bridge::SupportKind::Column;
    supports.push_back({{"index", i + 1},
                        {"kind", column ? "column" : "abutment"},
                        {"nominal", supportJson(b.nominal, i, 0.0)},
                        {"as_built", supportJson(b.model, i, b.support_y_m[i])}});
  }
  return {{"seed", b.seed},
          {"scale", b.scale},
          {"sigmas", {{"pier_along_m", b.sigmas.pier_along_m},
                      {"pier_across_m", b.sigmas.pier_across_m},
                      {"size_m", b.sigmas.size_m},
                      {"deck_elevation_m", b.sigmas.deck_elevation_m},
                      {"grade_pct", b.sigmas.grade_pct}}},
          {"supports", supports},
          {"deck", {{"nominal", deckJson(b.nominal)}, {"as_built", deckJson(b.model)}}}};
}

std::string asBuiltTable(const sim::AsBuiltBridge& b) {
  std::string out = fmt::format(
      "<p>The world was built from a perturbed copy of the description (seed {}; sigmas: "
      "along {:.3g} m, across {:.3g} m, sizes {:.3g} m, deck elevation {:.3g} m, grade "
      "{:.3g} %{}); planning and the autonomy used the description. Every figure is in "
      "as-built.json.</p>\n<table>\n<tr><th>part</th><th>quantity</th><th>nominal</th>"
      "<th>as built</th><th>difference</th></tr>\n",
      b.seed, b.sigmas.pier_along_m, b.sigmas.pier_across_m, b.sigmas.size_m,
      b.sigmas.deck_elevation_m, b.sigmas.grade_pct,
      b.scale < 1.0 ? fmt::format("; draws scaled by {:g} to keep the geometry possible", b.scale)
                    : std::string());
  for (std::size_t i = 0; i < b.model.supports.size(); ++i) {
    const auto& n = b.nominal.supports[i];
    const auto& s = b.model.supports[i];
    const std::string part = fmt::format(
        "support {} ({})", i + 1, s.kind == bridge::SupportKind::Column ? "column" : "abutment");
    out += row(part, "x m (along)", n.x_m, s.x_m, 3);
    if (s.kind == bridge::SupportKind::Column) out += row(part, "y m (across)", 0.0, b.support_y_m[i], 3);
    out += row(part, "width m (along)", n.width_m, s.width_m, 3);
    out += row(part, "depth m (across)", n.depth_m, s.depth_m, 3);
    out += row(part, "soffit z m", b.nominal.girderBottomZ(n.x_m), b.model.girderBottomZ(s.x_m), 3);
  }
  const auto& nd = b.nominal;
  const auto& md = b.model;
  out += row("deck", "top z at x = 0 m", nd.profile.start_z_m, md.profile.start_z_m, 3);
  out += row("deck", "grade %", 100.0 * nd.profile.grade, 100.0 * md.profile.grade, 3);
  const double end_x = md.girderEndX();
  out += row("deck", fmt::format("top z at the far end (x {:.1f} m)", end_x),
             nd.deckTopZ(nd.girderEndX()), md.deckTopZ(end_x), 3);
  out += row("girder", "bottom width m", nd.girder.bottom_width_m, md.girder.bottom_width_m, 3);
  out += row("girder", "deck width m", nd.girder.deck_width_m, md.girder.deck_width_m, 3);
  for (std::size_t i = 0; i < md.girder.depth_at_supports_m.size(); ++i) {
    out += row("girder", fmt::format("depth at support {} m", i + 1),
               nd.girder.depth_at_supports_m[i], md.girder.depth_at_supports_m[i], 3);
  }
  if (md.girder.mid_span_depth_m && nd.girder.mid_span_depth_m) {
    out += row("girder", "mid-span depth m", *nd.girder.mid_span_depth_m, *md.girder.mid_span_depth_m, 3);
  }
  return out + "</table>\n";
}

}  // namespace bi::report
