#include "campaign/campaign_html.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <tuple>

#include "core/input_error.hpp"
#include "report/svg_chart.hpp"

namespace bi::campaign {
namespace {

using report::escapeXml;

int group(const RunResult& run) {
  if (run.outcome == kNotPlanned) return 0;
  return run.completed ? 2 : 1;
}

// Unknown figures sort as the lowest: a run that never measured them is no better.
double sortable(double value) { return std::isfinite(value) ? value : -1e300; }

std::string figure(double value, const char* format) {
  return std::isfinite(value) ? fmt::format(fmt::runtime(format), value) : std::string("—");
}

// A relative link, percent-encoding what a URL path may not hold as is.
std::string href(const std::string& path) {
  std::string out;
  for (const unsigned char c : path) {
    if (std::isalnum(c) || std::string_view("/._-~").find(static_cast<char>(c)) !=
                               std::string_view::npos) {
      out += static_cast<char>(c);
    } else {
      out += fmt::format("%{:02X}", c);
    }
  }
  return out;
}

std::string statusOf(const RunResult& run) {
  if (run.outcome == kNotPlanned) return "not planned";
  if (run.completed) return "completed";
  return run.outcome.empty() ? std::string("failed") : run.outcome;
}

const char* statusClass(const RunResult& run) {
  switch (group(run)) {
    case 0: return "refused";
    case 1: return "failed";
    default: return "completed";
  }
}

constexpr const char* kStyle = R"(
body{font-family:system-ui,sans-serif;margin:1.5em;color:#222;max-width:80em}
h1{font-size:1.4em}table{border-collapse:collapse;margin:0.8em 0}
th,td{border:1px solid #ccc;padding:0.25em 0.6em;text-align:left;vertical-align:top}
th{background:#f2f2f2}td.num{text-align:right;font-variant-numeric:tabular-nums}
tr.refused td.status{background:#f6d6d6}tr.failed td.status{background:#fbe3c4}
tr.completed td.status{background:#d9efd9}td.why{min-width:24em;max-width:48em}
td.name{white-space:nowrap}#shown{margin-left:1em;color:#555}
.summary td:first-child{font-weight:600}.note{color:#555}
)";

// Hides completed runs on request and says how many rows are shown. It also marks the body
// once it has run, so a test that loads the page can tell the script ran to its end.
constexpr const char* kScript = R"(
(function () {
  var box = document.getElementById('only-failed');
  var rows = document.querySelectorAll('#runs tbody tr');
  var shown = document.getElementById('shown');
  function apply() {
    var count = 0;
    rows.forEach(function (row) {
      var hide = box.checked && row.getAttribute('data-status') === 'completed';
      row.hidden = hide;
      if (!hide) count += 1;
    });
    shown.textContent = count + ' of ' + rows.length + ' runs shown';
  }
  box.addEventListener('change', apply);
  apply();
  document.body.setAttribute('data-script', 'ran');
})();
)";

std::string summaryTable(const Campaign& campaign) {
  const CampaignSummary s = summarize(campaign.runs);
  const CampaignInfo& info = campaign.info;
  std::string rows;
  const auto row = [&rows](const std::string& name, const std::string& value) {
    rows += "<tr><td>" + escapeXml(name) + "</td><td>" + value + "</td></tr>\n";
  };
  row("runs", fmt::format("{}{}", s.runs,
                          s.runs == info.total_runs
                              ? std::string()
                              : fmt::format(" of the campaign's {}", info.total_runs)));
  row("planned", fmt::format("{}", s.planned));
  row("completed", fmt::format("{} ({})", s.completed, figure(s.completed_pct, "{:.1f} %")));
  row("lowest coverage of a flown run", figure(s.coverage_min_pct, "{:.1f} %"));
  row("closest approach to any solid", figure(s.min_clearance_m, "{:.2f} m"));
  row("wind", info.wind_mps ? fmt::format("{:g} m/s mean", *info.wind_mps)
                            : std::string("the mission file's"));
  row("mission file", info.mission.empty() ? std::string("the defaults")
                                            : escapeXml(info.mission));
  if (!info.shard.empty()) row("shard", escapeXml(info.shard));
  if (!info.merged_from.empty()) {
    std::string sources;
    for (const auto& from : info.merged_from) {
      sources += (sources.empty() ? "" : ", ") + escapeXml(from);
    }
    row("merged from", sources);
  }
  if (info.missing_runs > 0) {
    row("missing", fmt::format("{} runs are in no merged shard", info.missing_runs));
  }
  return "<table class=\"summary\">\n" + rows + "</table>\n";
}

std::string runRow(const RunResult& run) {
  const std::string why = run.outcome == kNotPlanned ? run.refusal : run.failure;
  const std::string link = run.report.empty()
                               ? std::string("—")
                               : "<a href=\"" + escapeXml(href(run.report)) + "\">report</a>";
  return fmt::format(
      "<tr id=\"run-{}\" class=\"{}\" data-status=\"{}\"><td class=\"num\">{}</td>"
      "<td class=\"status\">{}</td><td class=\"name\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td>"
      "<td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td>"
      "<td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"why\">{}</td><td>{}</td></tr>\n",
      run.index, statusClass(run), statusClass(run), run.index, escapeXml(statusOf(run)),
      escapeXml(run.bridge), run.bridge_seed ? std::to_string(*run.bridge_seed) : "—",
      run.sim_seed, figure(run.coverage_min_pct, "{:.1f}"), figure(run.coverage_mean_pct, "{:.1f}"),
      figure(run.min_clearance_m, "{:.2f}"), figure(run.sim_time_s, "{:.0f}"),
      figure(run.wall_time_s, "{:.1f}"), why.empty() ? std::string() : escapeXml(why), link);
}

}  // namespace

std::vector<std::size_t> worstFirst(const std::vector<RunResult>& runs) {
  std::vector<std::size_t> order(runs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto key = [&runs](std::size_t i) {
    const RunResult& r = runs[i];
    return std::make_tuple(group(r), sortable(r.coverage_min_pct), sortable(r.min_clearance_m),
                           r.index);
  };
  std::stable_sort(order.begin(), order.end(),
                   [&key](std::size_t a, std::size_t b) { return key(a) < key(b); });
  return order;
}

std::string campaignHtml(const Campaign& campaign) {
  const CampaignSummary s = summarize(campaign.runs);
  std::string rows;
  for (const std::size_t i : worstFirst(campaign.runs)) rows += runRow(campaign.runs[i]);
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>Campaign: {} of {} runs completed</title>\n<style>{}</style>\n</head>\n<body>\n"
      "<h1>Mission campaign: {} of {} runs completed</h1>\n{}"
      "<p class=\"note\">Runs worst first: not planned, then failed, then by lowest coverage and "
      "closest approach. Coverage in % of the planned surfaces' cells, closest approach in m to "
      "any solid, times in s.</p>\n"
      "<p><label><input type=\"checkbox\" id=\"only-failed\"> only runs that did not "
      "complete</label> <span id=\"shown\"></span></p>\n"
      "<table id=\"runs\">\n<thead><tr><th>run</th><th>status</th><th>bridge</th>"
      "<th>bridge seed</th><th>sim seed</th><th>coverage min %</th><th>coverage mean %</th>"
      "<th>closest m</th><th>sim time s</th><th>wall time s</th><th>why</th><th>report</th>"
      "</tr></thead>\n<tbody>\n{}</tbody>\n</table>\n<script>{}</script>\n</body>\n</html>\n",
      s.completed, s.runs, kStyle, s.completed, s.runs, summaryTable(campaign), rows, kScript);
}

std::string writeCampaignHtml(const std::string& directory, const Campaign& campaign) {
  const std::string path = (std::filesystem::path(directory) / "campaign.html").string();
  std::ofstream out(path, std::ios::binary);
  out << campaignHtml(campaign);
  if (!out) throw InputError({path, 0, 0}, "cannot write the file");
  return path;
}

}  // namespace bi::campaign
