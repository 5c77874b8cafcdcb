#include "planning/plan.hpp"

#include <array>
#include <cstdio>
#include <utility>

#include "bridge/surfaces.hpp"

namespace bi::planning {
namespace {

constexpr std::array<std::pair<LegKind, std::string_view>, 3> kLegKinds{{
    {LegKind::Inspect, "inspect"},
    {LegKind::Transit, "transit"},
    {LegKind::Hop, "hop"},
}};
constexpr std::array<std::pair<PlanStatus, std::string_view>, 2> kStatuses{{
    {PlanStatus::Optimal, "optimal"},
    {PlanStatus::Feasible, "feasible"},
}};

template <typename Enum, std::size_t N>
std::string_view nameOf(const std::array<std::pair<Enum, std::string_view>, N>& table, Enum value) {
  for (const auto& [candidate, text] : table) {
    if (candidate == value) return text;
  }
  return "?";
}

template <typename Enum, std::size_t N>
std::optional<Enum> valueOf(const std::array<std::pair<Enum, std::string_view>, N>& table,
                            std::string_view text) {
  for (const auto& [value, name] : table) {
    if (name == text) return value;
  }
  return std::nullopt;
}

}  // namespace

std::string_view toString(LegKind kind) { return nameOf(kLegKinds, kind); }
std::optional<LegKind> legKindFromString(std::string_view text) { return valueOf(kLegKinds, text); }
std::string_view toString(PlanStatus status) { return nameOf(kStatuses, status); }
std::optional<PlanStatus> planStatusFromString(std::string_view text) {
  return valueOf(kStatuses, text);
}

std::vector<std::string> Plan::inspectionOrder() const {
  std::vector<std::string> order;
  for (const auto& leg : legs) {
    if (leg.inspect()) order.push_back(leg.surface);
  }
  return order;
}

std::vector<std::string> sweepClearanceWarnings(const Plan& plan, double clearance_m) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < plan.legs.size(); ++i) {
    const Leg& leg = plan.legs[i];
    if (!leg.sweep_clearance_m || !(*leg.sweep_clearance_m < clearance_m)) continue;
    const geometry::Vec3 at = leg.sweep_closest.value_or(leg.entry.position);
    char line[320];
    std::snprintf(line, sizeof line,
                  "leg %zu (%s %s) sweeps %.2f m from the structure at (%.1f, %.1f, %.1f) m, "
                  "nearer than %.2f m: the drone backs away there, and may bump along it",
                  i + 1, leg.routine ? std::string(bridge::toString(*leg.routine)).c_str() : "-",
                  leg.surface.c_str(), *leg.sweep_clearance_m, at.x(), at.y(), at.z(),
                  clearance_m);
    out.emplace_back(line);
  }
  return out;
}

std::vector<std::string> placementNotes(const Plan& plan) {
  std::vector<std::string> out;
  for (const auto& refusal : plan.refused) {
    out.push_back("warning: surface " + refusal.surface + " is not planned: " + refusal.reason);
  }
  for (std::size_t i = 0; i < plan.legs.size(); ++i) {
    const Leg& leg = plan.legs[i];
    if (!leg.inspect() || leg.adjusted_because.empty()) continue;
    out.push_back("note: leg " + std::to_string(i + 1) + " (" + leg.surface +
                  "): " + leg.adjusted_because);
  }
  return out;
}

}  // namespace bi::planning
