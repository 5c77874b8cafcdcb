#pragma once
// trajectory.csv (truth and commands over time) and events.csv (the autopilot's decisions).
// Columns are listed in docs/missions.md; a value never measured is an empty field.

#include <ostream>

#include "mission/result.hpp"

namespace bi::report {

void writeTrajectoryCsv(std::ostream& out, const mission::MissionLog& log);
void writeEventsCsv(std::ostream& out, const mission::MissionLog& log);

}  // namespace bi::report
