#pragma once
// campaign.html: one self-contained page (inline CSS, one small inline script, no network):
// the summary at the top, then every run worst first — not planned, then failed, then by
// lowest coverage and closest approach — each with why it failed and a link to its report.

#include <cstddef>
#include <string>
#include <vector>

#include "campaign/campaign_json.hpp"

namespace bi::campaign {

// The order the page lists the runs in: positions into `runs`, worst first. Not planned runs
// first, then runs that did not complete (failed, crashed, hung), then completed ones; within
// each group the lowest coverage_min_pct first (unknown counts lowest), then the closest
// approach, then campaign order.
std::vector<std::size_t> worstFirst(const std::vector<RunResult>& runs);

std::string campaignHtml(const Campaign& campaign);

// Writes directory/campaign.html; throws bi::InputError when it cannot.
std::string writeCampaignHtml(const std::string& directory, const Campaign& campaign);

}  // namespace bi::campaign
