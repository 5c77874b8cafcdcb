#include "planning/plan_json.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "planning/throw_input_error.hpp"

namespace bi::planning {
namespace {

using nlohmann::json;

json vecToJson(const geometry::Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

json nodeToJson(const PlanNode& node) {
  return json{{"id", node.id}, {"position", vecToJson(node.position)}};
}

// Reads fields with the path of each one, so an error says exactly which field is wrong.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throwInputError(file_, 0, 0, field, field + ": " + what);
  }

  const json& member(const json& object, const std::string& key, const std::string& field) const {
    if (!object.is_object()) fail(field, "expected an object");
    const auto found = object.find(key);
    if (found == object.end()) fail(join(field, key), "missing");
    return *found;
  }

  double number(const json& value, const std::string& field) const {
    if (!value.is_number()) fail(field, "expected a number");
    const double x = value.get<double>();
    if (!std::isfinite(x)) fail(field, "not finite");
    return x;
  }

  int integer(const json& value, const std::string& field) const {
    if (!value.is_number_integer()) fail(field, "expected an integer");
    const auto x = value.get<long long>();
    if (x < -1 || x > 1'000'000'000) fail(field, "out of range");
    return static_cast<int>(x);
  }

  std::string text(const json& value, const std::string& field) const {
    if (!value.is_string()) fail(field, "expected a string");
    return value.get<std::string>();
  }

  bool boolean(const json& value, const std::string& field) const {
    if (!value.is_boolean()) fail(field, "expected true or false");
    return value.get<bool>();
  }

  geometry::Vec3 vec(const json& value, const std::string& field) const {
    if (!value.is_array() || value.size() != 3) fail(field, "expected [x, y, z]");
    return {number(value[0], field + "[0]"), number(value[1], field + "[1]"),
            number(value[2], field + "[2]")};
  }

  std::optional<geometry::Vec3> optionalVec(const json& object, const std::string& key,
                                            const std::string& field) const {
    const auto found = object.find(key);
    if (found == object.end() || found->is_null()) return std::nullopt;
    return vec(*found, join(field, key));
  }

  PlanNode node(const json& value, const std::string& field) const {
    PlanNode out;
    out.id = integer(member(value, "id", field), join(field, "id"));
    out.position = vec(member(value, "position", field), join(field, "position"));
    return out;
  }

  std::vector<int> ids(const json& value, const std::string& field) const {
    if (!value.is_array()) fail(field, "expected an array of node ids");
    std::vector<int> out;
    out.reserve(value.size());
    for (std::size_t i = 0; i < value.size(); ++i) {
      out.push_back(integer(value[i], field + "[" + std::to_string(i) + "]"));
    }
    return out;
  }

  static std::string join(const std::string& field, const std::string& key) {
    return field.empty() ? key : field + "." + key;
  }

 private:
  std::string file_;
};

Leg legFromJson(const Reader& in, const json& value, const std::string& field) {
  Leg leg;
  const std::string kind_text = in.text(in.member(value, "kind", field), field + ".kind");
  const auto kind = legKindFromString(kind_text);
  if (!kind) in.fail(field + ".kind", "unknown leg kind '" + kind_text + "' (inspect, transit, hop)");
  leg.kind = *kind;
  leg.surface = in.text(in.member(value, "surface", field), field + ".surface");
  const json& routine = in.member(value, "routine", field);
  if (!routine.is_null()) {
    const std::string text = in.text(routine, field + ".routine");
    const auto parsed = bridge::routineFromString(text);
    if (!parsed) in.fail(field + ".routine", "unknown routine '" + text + "' (GR GL CU CD BR BL TR TL)");
    leg.routine = *parsed;
  }
  if (leg.kind != LegKind::Hop && !leg.routine) {
    in.fail(field + ".routine", "an " + kind_text + " leg needs a routine");
  }
  if (leg.kind != LegKind::Hop && leg.surface.empty()) {
    in.fail(field + ".surface", "an " + kind_text + " leg needs a surface");
  }
  if (const auto found = value.find("inspect"); found != value.end()) {
    if (in.boolean(*found, field + ".inspect") != leg.inspect()) {
      in.fail(field + ".inspect", "contradicts kind '" + kind_text + "'");
    }
  }
  leg.entry = in.node(in.member(value, "entry", field), field + ".entry");
  leg.exit = in.node(in.member(value, "exit", field), field + ".exit");
  if (const auto found = value.find("waypoints"); found != value.end() && !found->is_null()) {
    if (!found->is_array()) in.fail(field + ".waypoints", "expected an array of [x, y, z]");
    for (std::size_t i = 0; i < found->size(); ++i) {
      leg.waypoints.push_back(in.vec((*found)[i], field + ".waypoints[" + std::to_string(i) + "]"));
    }
  }
  if (const auto found = value.find("standoff_m"); found != value.end()) {
    leg.standoff_m = in.number(*found, field + ".standoff_m");
    if (leg.standoff_m < 0.0) in.fail(field + ".standoff_m", "negative");
  }
  // Optional: plans written before slabs carried their edges have no such field.
  if (const auto found = value.find("slab_edges_m"); found != value.end() && !found->is_null()) {
    const std::string edges_field = field + ".slab_edges_m";
    if (!found->is_object()) in.fail(edges_field, "expected {\"left\": m, \"right\": m} or null");
    if (leg.kind == LegKind::Hop) in.fail(edges_field, "a hop leg sweeps no slab: use null");
    for (auto it = found->begin(); it != found->end(); ++it) {
      if (it.key() != "left" && it.key() != "right") {
        in.fail(edges_field + "." + it.key(), "unknown key (left, right)");
      }
    }
    bridge::SlabEdges edges;
    edges.left_m = in.number(in.member(*found, "left", edges_field), edges_field + ".left");
    edges.right_m = in.number(in.member(*found, "right", edges_field), edges_field + ".right");
    if (edges.left_m < 0.0) in.fail(edges_field + ".left", "negative");
    if (edges.right_m < 0.0) in.fail(edges_field + ".right", "negative");
    leg.slab_edges = edges;
  }
  // Optional: plans written before girder legs carried it have no such field.
  if (const auto found = value.find("surface_beyond_exit_m");
      found != value.end() && !found->is_null()) {
    leg.surface_beyond_exit_m = in.number(*found, field + ".surface_beyond_exit_m");
  }
  // Optional: written by the planner where the bridge's solids are known.
  if (const auto found = value.find("sweep_clearance_m");
      found != value.end() && !found->is_null()) {
    leg.sweep_clearance_m = in.number(*found, field + ".sweep_clearance_m");
    if (*leg.sweep_clearance_m < 0.0) in.fail(field + ".sweep_clearance_m", "negative");
  }
  if (const auto found = value.find("sweep_closest"); found != value.end() && !found->is_null()) {
    leg.sweep_closest = in.vec(*found, field + ".sweep_closest");
  }
  // Optional: plans written before legs carried their path have none.
  if (const auto found = value.find("path"); found != value.end() && !found->is_null()) {
    if (!found->is_array()) in.fail(field + ".path", "expected an array of [x, y, z]");
    for (std::size_t i = 0; i < found->size(); ++i) {
      leg.path.push_back(in.vec((*found)[i], field + ".path[" + std::to_string(i) + "]"));
    }
    if (leg.path.size() == 1) in.fail(field + ".path", "a path needs its entry and its exit");
  }
  if (const auto found = value.find("clearance_m"); found != value.end() && !found->is_null()) {
    leg.clearance_m = in.number(*found, field + ".clearance_m");
    if (*leg.clearance_m < 0.0) in.fail(field + ".clearance_m", "negative");
  }
  // Optional: written by the planner's sweep placement.
  if (const auto found = value.find("below_top_m"); found != value.end() && !found->is_null()) {
    leg.below_top_m = in.number(*found, field + ".below_top_m");
    if (*leg.below_top_m < 0.0) in.fail(field + ".below_top_m", "negative");
  }
  if (const auto found = value.find("adjusted_because"); found != value.end() && !found->is_null()) {
    leg.adjusted_because = in.text(*found, field + ".adjusted_because");
  }
  if (const auto found = value.find("not_flown_m"); found != value.end() && !found->is_null()) {
    leg.not_flown_m = in.number(*found, field + ".not_flown_m");
    if (leg.not_flown_m < 0.0) in.fail(field + ".not_flown_m", "negative");
  }
  if (const auto found = value.find("off_face"); found != value.end() && !found->is_null()) {
    if (!found->is_boolean()) in.fail(field + ".off_face", "must be true or false");
    leg.off_face = found->get<bool>();
  }
  leg.length_m = in.number(in.member(value, "length_m", field), field + ".length_m");
  leg.duration_s = in.number(in.member(value, "duration_s", field), field + ".duration_s");
  if (leg.length_m < 0.0) in.fail(field + ".length_m", "negative");
  if (leg.duration_s < 0.0) in.fail(field + ".duration_s", "negative");
  return leg;
}

}  // namespace

json planToJson(const Plan& plan) {
  json legs = json::array();
  for (const auto& leg : plan.legs) {
    json waypoints = json::array();
    for (const auto& p : leg.waypoints) waypoints.push_back(vecToJson(p));
    json path = json::array();
    for (const auto& p : leg.path) path.push_back(vecToJson(p));
    legs.push_back(json{
        {"kind", std::string(toString(leg.kind))},
        {"inspect", leg.inspect()},
        {"surface", leg.surface},
        {"routine", leg.routine ? json(std::string(bridge::toString(*leg.routine))) : json(nullptr)},
        {"entry", nodeToJson(leg.entry)},
        {"exit", nodeToJson(leg.exit)},
        {"standoff_m", leg.standoff_m},
        {"slab_edges_m", leg.slab_edges ? json{{"left", leg.slab_edges->left_m},
                                               {"right", leg.slab_edges->right_m}}
                                        : json(nullptr)},
        {"surface_beyond_exit_m",
         leg.surface_beyond_exit_m ? json(*leg.surface_beyond_exit_m) : json(nullptr)},
        {"sweep_clearance_m", leg.sweep_clearance_m ? json(*leg.sweep_clearance_m) : json(nullptr)},
        {"sweep_closest", leg.sweep_closest ? vecToJson(*leg.sweep_closest) : json(nullptr)},
        {"below_top_m", leg.below_top_m ? json(*leg.below_top_m) : json(nullptr)},
        {"adjusted_because", leg.adjusted_because.empty() ? json(nullptr) : json(leg.adjusted_because)},
        {"not_flown_m", leg.not_flown_m},
        {"off_face", leg.off_face},
        {"waypoints", waypoints},
        {"path", path},
        {"clearance_m", leg.clearance_m ? json(*leg.clearance_m) : json(nullptr)},
        {"length_m", leg.length_m},
        {"duration_s", leg.duration_s},
    });
  }
  json refused = json::array();
  for (const auto& r : plan.refused) refused.push_back(json{{"surface", r.surface}, {"reason", r.reason}});
  return json{
      {"bridge", plan.bridge},
      {"refused", refused},
      {"from_model", plan.from_model},
      {"launch", plan.launch ? vecToJson(*plan.launch) : json(nullptr)},
      {"landing", plan.landing ? vecToJson(*plan.landing) : json(nullptr)},
      {"nominal_speed_mps", plan.nominal_speed_mps},
      {"legs", legs},
      {"tour", plan.tour},
      {"nodes", plan.nodes},
      {"cost", plan.cost},
      {"length_m", plan.length_m},
      {"duration_s", plan.duration_s},
      {"status", std::string(toString(plan.status))},
      {"solver", plan.solver},
      {"solve_time_s", plan.solve_time_s},
  };
}

Plan planFromJson(const json& value, const std::string& path_for_messages) {
  const Reader in(path_for_messages);
  if (!value.is_object()) in.fail("plan", "expected a JSON object");
  Plan plan;
  plan.bridge = in.text(in.member(value, "bridge", ""), "bridge");
  plan.from_model = in.boolean(in.member(value, "from_model", ""), "from_model");
  plan.launch = in.optionalVec(value, "launch", "");
  plan.landing = in.optionalVec(value, "landing", "");
  plan.nominal_speed_mps =
      in.number(in.member(value, "nominal_speed_mps", ""), "nominal_speed_mps");
  if (plan.nominal_speed_mps <= 0.0) in.fail("nominal_speed_mps", "must be > 0");
  const json& legs = in.member(value, "legs", "");
  if (!legs.is_array()) in.fail("legs", "expected an array");
  for (std::size_t i = 0; i < legs.size(); ++i) {
    plan.legs.push_back(legFromJson(in, legs[i], "legs[" + std::to_string(i) + "]"));
  }
  plan.tour = in.ids(in.member(value, "tour", ""), "tour");
  plan.nodes = in.ids(in.member(value, "nodes", ""), "nodes");
  if (plan.nodes.size() != 2 * plan.tour.size()) {
    in.fail("nodes", "must hold an entry and an exit for each of the tour's " +
                         std::to_string(plan.tour.size()) + " surfaces");
  }
  plan.cost = in.number(in.member(value, "cost", ""), "cost");
  plan.length_m = in.number(in.member(value, "length_m", ""), "length_m");
  plan.duration_s = in.number(in.member(value, "duration_s", ""), "duration_s");
  const std::string status = in.text(in.member(value, "status", ""), "status");
  const auto parsed = planStatusFromString(status);
  if (!parsed) in.fail("status", "unknown status '" + status + "' (optimal, feasible)");
  plan.status = *parsed;
  plan.solver = in.text(in.member(value, "solver", ""), "solver");
  plan.solve_time_s = in.number(in.member(value, "solve_time_s", ""), "solve_time_s");
  // Optional: plans written before the planner could refuse a surface have none.
  if (const auto found = value.find("refused"); found != value.end() && !found->is_null()) {
    if (!found->is_array()) in.fail("refused", "expected an array");
    for (std::size_t i = 0; i < found->size(); ++i) {
      const std::string field = "refused[" + std::to_string(i) + "]";
      plan.refused.push_back({in.text(in.member((*found)[i], "surface", field), field + ".surface"),
                              in.text(in.member((*found)[i], "reason", field), field + ".reason")});
    }
  }
  return plan;
}

std::string writePlanJson(const Plan& plan, int indent) {
  return planToJson(plan).dump(indent < 0 ? -1 : indent);
}

Plan parsePlanJson(const std::string& text, const std::string& path_for_messages) {
  json value;
  try {
    value = json::parse(text);
  } catch (const json::parse_error& error) {
    // nlohmann gives a byte offset; turn it into the line and column an editor jumps to.
    int line = 1;
    int column = 1;
    const std::size_t end = std::min<std::size_t>(error.byte == 0 ? 0 : error.byte - 1, text.size());
    for (std::size_t i = 0; i < end; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throwInputError(path_for_messages, line, column, {}, "not valid JSON");
  }
  return planFromJson(value, path_for_messages);
}

Plan loadPlanJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throwInputError(path, "cannot open the plan file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parsePlanJson(buffer.str(), path);
}

}  // namespace bi::planning
