#pragma once
// The supervisor's decisions as CSV (the mission's events.csv): one row per SupervisorEvent,
// columns as in docs/control.md "Event log". Reasons are quoted (they contain commas).

#include <ostream>
#include <string>
#include <vector>

#include "autonomy/supervisor_types.hpp"

namespace bi::autonomy {

std::string eventsCsvHeader();
std::string eventCsvRow(const SupervisorEvent& event);
void writeEventsCsv(std::ostream& out, const std::vector<SupervisorEvent>& events);

}  // namespace bi::autonomy
