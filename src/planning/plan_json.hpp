#pragma once
// Plan <-> JSON. The CLI prints it, the supervisor and mission read it back: the round trip is
// lossless for every field (doubles are written with full precision).
//
//   {"bridge": "...", "from_model": true, "launch": [x,y,z] | null, "landing": [x,y,z] | null,
//    "nominal_speed_mps": 0.5,
//    "legs": [{"kind": "inspect"|"transit"|"hop", "inspect": bool, "surface": "K",
//              "routine": "CU" | null, "entry": {"id": 1, "position": [x,y,z]},
//              "exit": {...}, "standoff_m": 4.5,
//              "slab_edges_m": {"left": .., "right": ..} | null (optional: absent = null),
//              "waypoints": [[x,y,z], ...], "length_m": .., "duration_s": ..}],
//    "tour": [...], "nodes": [...], "cost": .., "length_m": .., "duration_s": ..,
//    "status": "optimal"|"feasible", "solver": "exact", "solve_time_s": ..}

#include <string>

#include <nlohmann/json.hpp>

#include "planning/plan.hpp"

namespace bi::planning {

nlohmann::json planToJson(const Plan& plan);

// Throws bi::InputError naming the offending field ("legs[3].routine") on anything missing,
// of the wrong type, unknown or non-finite.
Plan planFromJson(const nlohmann::json& json, const std::string& path_for_messages);

// Text forms; `indent` < 0 prints compact. parsePlanJson reports syntax errors with line and
// column.
std::string writePlanJson(const Plan& plan, int indent = 2);
Plan parsePlanJson(const std::string& text, const std::string& path_for_messages);
Plan loadPlanJson(const std::string& path);

}  // namespace bi::planning
