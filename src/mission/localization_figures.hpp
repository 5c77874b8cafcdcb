#pragma once
// How well the autonomy knew where it was, measured against truth after the flight (the
// autonomy never sees truth; these figures are for the report and the benchmarks):
//   localization_rms_m / localization_max_m — the localized position against the true one,
//     over every trajectory sample where the autonomy had a localized position;
//   hop_arrival_errors_m — for every hop that ended, the true position when the autonomy
//     ended it (its leg's end in the log) against the hop's planned end.

#include "mission/result.hpp"
#include "planning/plan.hpp"

namespace bi::mission {

// Fills the localization and hop-arrival fields of `result` from the log.
void measureLocalization(const MissionLog& log, const planning::Plan& plan, MissionResult& result);

}  // namespace bi::mission
