#include "report/html_report.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "planning/plan_svg.hpp"
#include "report/as_built_report.hpp"
#include "report/svg_chart.hpp"

namespace bi::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kMaxEventRows = 300;

std::string num(double value, int digits = 2) {
  return std::isfinite(value) ? fmt::format("{:.{}f}", value, digits) : std::string("–");
}

// Red at 0 %, amber around 80 %, green from 95 % on: the threshold reads at a glance.
std::string coverageColor(double pct) {
  if (!std::isfinite(pct)) return "#cccccc";
  if (pct >= 95.0) return "#2ca02c";
  const double hue = std::clamp(pct, 0.0, 95.0) / 95.0 * 60.0;
  return fmt::format("hsl({:.0f},80%,50%)", hue);
}

const mission::TrajectorySample* sampleAt(const std::vector<mission::TrajectorySample>& samples,
                                          double t) {
  if (samples.empty()) return nullptr;
  const auto it = std::lower_bound(samples.begin(), samples.end(), t,
                                   [](const auto& s, double value) { return s.t_s < value; });
  return it == samples.end() ? &samples.back() : &*it;
}

// Side view (x, z) or top view (x, y) of the bridge's surfaces, coloured by coverage, with the
// flown path and the switch points.
std::string pathView(const ReportInputs& in, bool top) {
  const auto& run = *in.run;
  Chart chart(1100, top ? 380 : 420,
              top ? "Top view: flown path over the bridge" : "Side view: flown path over the bridge",
              "x along the bridge (m)", top ? "y across (m)" : "z up (m)");
  chart.setEqualAspect(true);
  auto coord = [top](const geometry::Vec3& p) { return top ? p.y() : p.z(); };
  for (const auto& surface : in.surfaces->surfaces) {
    double pct = kNaN;
    for (const auto& s : run.result.surfaces) {
      if (s.id == surface.id) pct = s.coverage_pct;
    }
    std::vector<double> xs, ys;
    for (const auto& v : surface.polygon.vertices) {
      xs.push_back(v.x());
      ys.push_back(coord(v));
    }
    chart.addPolygon(xs, ys, coverageColor(pct), "#7f0000",
                     fmt::format("{} ({}) covered {}%", surface.id,
                                 bridge::toString(surface.kind), num(pct, 1)));
  }
  mission::TrajectorySample none;
  Series path;
  path.color = "#1f3fbf";
  path.label = "flown path (truth)";
  for (const auto& s : run.log.trajectory) {
    path.x.push_back(s.position.x());
    path.y.push_back(coord(s.position));
  }
  chart.addSeries(path);
  for (const auto& surface : in.surfaces->surfaces) {
    geometry::Vec3 centre = geometry::Vec3::Zero();
    for (const auto& v : surface.polygon.vertices) centre += v;
    if (!surface.polygon.vertices.empty()) {
      centre /= static_cast<double>(surface.polygon.vertices.size());
      chart.addText(centre.x(), coord(centre), surface.id, "#7f0000");
    }
  }
  if (!run.log.trajectory.empty()) {
    const auto& first = run.log.trajectory.front().position;
    chart.addMarker(first.x(), coord(first), "black", "launch");
  }
  int index = 0;
  for (const auto& sw : run.result.switches) {
    ++index;
    if (const auto* s = sampleAt(run.log.trajectory, sw.t_s)) {
      chart.addMarker(s->position.x(), coord(s->position), "#ff7f0e",
                      fmt::format("switch {} at {:.1f} s: {} → {} ({})", index, sw.t_s, sw.from,
                                  sw.to, sw.cue));
    }
  }
  return chart.svg();
}

double legStandoff(const ReportInputs& in, int leg) {
  if (leg < 0 || static_cast<std::size_t>(leg) >= in.plan->legs.size()) return kNaN;
  const auto* surface = in.surfaces->find(in.plan->legs[static_cast<std::size_t>(leg)].surface);
  return surface ? surface->standoff_m : kNaN;
}

bool girderLeg(const ReportInputs& in, int leg) {
  if (leg < 0 || static_cast<std::size_t>(leg) >= in.plan->legs.size()) return false;
  const auto* surface = in.surfaces->find(in.plan->legs[static_cast<std::size_t>(leg)].surface);
  return surface && surface->kind == bridge::SurfaceKind::Girder;
}

// The paper's control figures: the quantity and its target above, the correction below.
std::string controlFigures(const ReportInputs& in) {
  const auto& trajectory = in.run->log.trajectory;
  Series distance{{}, {}, "#1f77b4", "distance to the surface (truth)", 1.5, ""};
  Series measured{{}, {}, "#9467bd", "standoff measured by LiDAR", 1.0, "3 2"};
  Series target{{}, {}, "#d62728", "standoff target", 1.2, "6 3"};
  Series correction_x{{}, {}, "#2ca02c", "standoff correction (body x)", 1.5, ""};
  Series command_x{{}, {}, "#8c564b", "command (body x)", 1.0, "3 2"};
  Series altitude{{}, {}, "#1f77b4", "altitude z (truth)", 1.5, ""};
  Series altitude_target{{}, {}, "#d62728", "altitude target (girder legs)", 1.2, "6 3"};
  Series correction_z{{}, {}, "#2ca02c", "altitude / edge correction (body z)", 1.5, ""};
  Series command_z{{}, {}, "#8c564b", "command (body z)", 1.0, "3 2"};
  for (const auto& s : trajectory) {
    const double standoff = legStandoff(in, s.leg);
    const bool on_sweep = s.following && std::isfinite(s.standoff_error_m);
    for (Series* series : {&distance, &measured, &target, &correction_x, &command_x, &altitude,
                           &altitude_target, &correction_z, &command_z}) {
      series->x.push_back(s.t_s);
    }
    distance.y.push_back(on_sweep ? standoff + s.standoff_error_m : kNaN);
    measured.y.push_back(s.standoff_measured_m);
    target.y.push_back(on_sweep ? (std::isfinite(s.standoff_target_m) ? s.standoff_target_m
                                                                       : standoff)
                                : kNaN);
    correction_x.y.push_back(s.correction_body.x());
    command_x.y.push_back(s.command.linear_body.x());
    altitude.y.push_back(s.position.z());
    altitude_target.y.push_back(on_sweep && girderLeg(in, s.leg) ? s.position.z() - s.edge_error_m
                                                                 : kNaN);
    correction_z.y.push_back(s.correction_body.z());
    command_z.y.push_back(s.command.linear_body.z());
  }
  Chart standoff_chart(1100, 300, "Standoff from the surface being followed", "time (s)", "m");
  standoff_chart.addSeries(distance);
  standoff_chart.addSeries(measured);
  standoff_chart.addSeries(target);
  Chart vx(1100, 220, "Standoff correction velocity", "time (s)", "m/s");
  vx.addSeries(command_x);
  vx.addSeries(correction_x);
  Chart altitude_chart(1100, 300, "Altitude against the girder-edge target", "time (s)", "m");
  altitude_chart.addSeries(altitude);
  altitude_chart.addSeries(altitude_target);
  Chart vz(1100, 220, "Altitude correction velocity", "time (s)", "m/s");
  vz.addSeries(command_z);
  vz.addSeries(correction_z);
  return standoff_chart.svg() + vx.svg() + altitude_chart.svg() + vz.svg();
}

std::string coverageBars(const mission::MissionResult& result) {
  const double row = 22.0, label_w = 80.0, bar_w = 800.0;
  const double height = 40.0 + row * static_cast<double>(result.surfaces.size());
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
      "viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"sans-serif\" font-size=\"12\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
      label_w + bar_w + 120, height);
  const double x95 = label_w + bar_w * 0.95;
  double y = 20.0;
  for (const auto& s : result.surfaces) {
    const double pct = std::isfinite(s.coverage_pct) ? std::clamp(s.coverage_pct, 0.0, 100.0) : 0.0;
    out += fmt::format(
        "<text x=\"{:.0f}\" y=\"{:.1f}\" text-anchor=\"end\">{}</text>"
        "<rect x=\"{:.0f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"#eee\"/>"
        "<rect x=\"{:.0f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"{}\"/>"
        "<text x=\"{:.0f}\" y=\"{:.1f}\">{:.1f}% of {} cells</text>\n",
        label_w - 8, y + 14, escapeXml(s.id), label_w, y, bar_w, row - 4, label_w, y,
        bar_w * pct / 100.0, row - 4, coverageColor(s.coverage_pct), label_w + bar_w + 8, y + 14,
        s.coverage_pct, s.cells);
    y += row;
  }
  out += fmt::format(
      "<line x1=\"{0:.1f}\" y1=\"14\" x2=\"{0:.1f}\" y2=\"{1:.1f}\" stroke=\"#333\" "
      "stroke-dasharray=\"4 3\"/><text x=\"{0:.1f}\" y=\"11\" text-anchor=\"middle\">95%</text>\n"
      "</svg>\n",
      x95, y);
  return out;
}

std::string summaryTable(const ReportInputs& in) {
  const auto& r = in.run->result;
  auto row = [](const std::string& name, const std::string& value) {
    return fmt::format("<tr><th>{}</th><td>{}</td></tr>\n", escapeXml(name), escapeXml(value));
  };
  std::string out = "<table class=\"summary\">\n";
  out += row("outcome", fmt::format("{}{}", mission::toString(r.outcome),
                                    r.in_planned_order ? " (legs in the planned order)"
                                                       : " (legs NOT in the planned order)"));
  out += row("coverage min / mean", num(r.coverage_min_pct, 1) + " % / " +
                                        num(r.coverage_mean_pct, 1) + " %");
  out += row("closest approach to the structure", num(r.min_clearance_m) + " m");
  out += row("standoff RMS error", num(r.standoff_rms_m, 3) + " m");
  out += row("girder-edge altitude RMS error", num(r.edge_rms_m, 3) + " m");
  out += row("column centre-line RMS error", num(r.column_edge_rms_m, 3) + " m");
  out += row("routine switches", std::to_string(r.switches.size()));
  out += row("simulated time", num(r.sim_time_s, 1) + " s (watchdog at " +
                                   num(r.time_limit_s, 0) + " s)");
  out += row("wall time", num(r.wall_time_s, 2) + " s (" + num(r.real_time_factor, 0) +
                              "× real time)");
  out += row("seed / mean wind", fmt::format("{} / {} m/s", r.seed, num(r.wind_mean_mps, 1)));
  out += row("bridge", in.bridge_path);
  out += row("mission settings", in.mission_path.empty() ? "defaults" : in.mission_path);
  return out + "</table>\n";
}

std::string planTable(const ReportInputs& in) {
  const auto& plan = *in.plan;
  const auto& legs = in.run->result.legs;
  std::string out = fmt::format(
      "<p>{} legs, {:.1f} m, {:.0f} s at {:g} m/s; solver {} ({}).</p>\n<table>\n"
      "<tr><th>#</th><th>kind</th><th>routine</th><th>surface</th><th>entry → exit</th>"
      "<th>length m</th><th>planned s</th><th>flown from s</th><th>to s</th>"
      "<th>coverage %</th></tr>\n",
      plan.legs.size(), plan.length_m, plan.duration_s, plan.nominal_speed_mps,
      escapeXml(plan.solver), planning::toString(plan.status));
  auto node = [](const planning::PlanNode& n) {
    if (n.id == planning::kLaunchNodeId) return std::string("launch");
    if (n.id == planning::kLandingNodeId) return std::string("landing");
    return std::to_string(n.id);
  };
  for (std::size_t i = 0; i < plan.legs.size(); ++i) {
    const auto& leg = plan.legs[i];
    const mission::LegResult flown = i < legs.size() ? legs[i] : mission::LegResult{};
    out += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{} → {}</td><td>{:.1f}</td>"
        "<td>{:.0f}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
        i + 1, planning::toString(leg.kind),
        leg.routine ? std::string(bridge::toString(*leg.routine)) : std::string("–"),
        leg.surface.empty() ? std::string("–") : escapeXml(leg.surface), node(leg.entry),
        node(leg.exit), leg.length_m, leg.duration_s, num(flown.start_s, 1),
        num(flown.end_s, 1), num(flown.coverage_pct, 1));
  }
  return out + "</table>\n";
}

std::string eventTables(const mission::MissionRun& run) {
  std::string out = "<h3>Routine switches</h3>\n<table>\n<tr><th>#</th><th>t s</th><th>from</th>"
                    "<th>to</th><th>cue</th></tr>\n";
  int index = 0;
  for (const auto& s : run.result.switches) {
    out += fmt::format("<tr><td>{}</td><td>{:.1f}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                       ++index, s.t_s, escapeXml(s.from), escapeXml(s.to), escapeXml(s.cue));
  }
  out += "</table>\n";
  out += fmt::format("<h3>Decisions ({} in events.csv{})</h3>\n<table>\n<tr><th>t s</th>"
                     "<th>leg</th><th>state</th><th>decision</th><th>reason</th></tr>\n",
                     run.log.events.size(),
                     run.log.events.size() > kMaxEventRows ? ", the first shown here" : "");
  for (std::size_t i = 0; i < std::min(run.log.events.size(), kMaxEventRows); ++i) {
    const auto& e = run.log.events[i];
    out += fmt::format(
        "<tr><td>{:.1f}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n", e.t_s,
        e.leg + 1, escapeXml(e.state), escapeXml(e.decision), escapeXml(e.reason));
  }
  return out + "</table>\n";
}

// The world as built against the description, and the faults the simulator injected.
std::string asBuiltAndFaults(const ReportInputs& in) {
  std::string out;
  if (in.as_built != nullptr) out += "<h2>As built</h2>\n" + asBuiltTable(*in.as_built);
  const auto& faults = in.run->result.faults;
  if (faults.empty()) return out;
  out += "<h2>Injected faults</h2>\n<table>\n<tr><th>fault</th><th>from s</th><th>to s</th>"
         "<th>reached</th><th>expected</th></tr>\n";
  for (const auto& f : faults) {
    out += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                       escapeXml(f.description), num(f.start_s, 1), num(f.end_s, 1),
                       f.reached ? "yes" : "no", escapeXml(f.expected));
  }
  return out + "</table>\n";
}

}  // namespace

std::string reportHtml(const ReportInputs& in) {
  if (in.surfaces == nullptr || in.plan == nullptr || in.run == nullptr) {
    throw std::invalid_argument("reportHtml: surfaces, plan and run are required");
  }
  const auto& r = in.run->result;
  std::string out = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>Inspection mission: {0}</title>\n<style>\n"
      "body{{font-family:sans-serif;margin:24px;max-width:1160px;color:#222}}\n"
      "table{{border-collapse:collapse;margin:8px 0 16px}}\n"
      "td,th{{border:1px solid #ccc;padding:3px 8px;font-size:13px;text-align:left}}\n"
      "table.summary th{{background:#f4f4f4}}\n"
      ".verdict{{font-size:20px;font-weight:bold;color:{1}}}\n"
      "svg{{display:block;margin:6px 0;max-width:100%;height:auto}}\n</style>\n</head>\n<body>\n"
      "<h1>Inspection mission: {0}</h1>\n<p class=\"verdict\">{2}</p>\n",
      escapeXml(in.plan->bridge.empty() ? in.bridge_path : in.plan->bridge),
      r.completed ? "#2ca02c" : "#d62728",
      r.completed ? "Mission completed" : fmt::format("Mission failed: {}", mission::toString(r.outcome)));
  out += "<h2>Summary</h2>\n" + summaryTable(in);
  out += "<h2>Plan</h2>\n" + planTable(in);
  out += planning::planSvg(*in.surfaces, *in.plan);
  out += "<h2>Flown path</h2>\n<p>Surfaces are coloured by the camera coverage they received "
         "(green ≥ 95 %); orange dots are the routine switches (hover for the cue).</p>\n";
  out += pathView(in, false);
  out += pathView(in, true);
  out += "<h2>Control</h2>\n<p>While following a surface: the distance to it against the "
         "standoff target, the altitude against the girder-edge target, and the correction "
         "velocities the autonomy commanded.</p>\n";
  out += controlFigures(in);
  out += "<h2>Coverage per surface</h2>\n" + coverageBars(r);
  out += "<h2>Decisions</h2>\n" + eventTables(*in.run);
  out += asBuiltAndFaults(in);
  out += "</body>\n</html>\n";
  return out;
}

}  // namespace bi::report
