#include "bridge/surfaces.hpp"

#include <array>
#include <utility>

namespace bi::bridge {
namespace {

template <typename Enum, std::size_t N>
std::optional<Enum> lookup(const std::array<std::pair<Enum, std::string_view>, N>& table,
                           std::string_view text) {
  for (const auto& [value, name] : table) {
    if (name == text) return value;
  }
  return std::nullopt;
}

template <typename Enum, std::size_t N>
std::string_view name(const std::array<std::pair<Enum, std::string_view>, N>& table,
                      Enum value) {
  for (const auto& [candidate, text] : table) {
    if (candidate == value) return text;
  }
  return "?";
}

constexpr std::array<std::pair<SurfaceKind, std::string_view>, 4> kKinds{{
    {SurfaceKind::Girder, "girder"},
    {SurfaceKind::Column, "column"},
    {SurfaceKind::Bottom, "bottom"},
    {SurfaceKind::Top, "top"},
}};
constexpr std::array<std::pair<Face, std::string_view>, 4> kFaces{{
    {Face::Left, "left"},
    {Face::Right, "right"},
    {Face::Bottom, "bottom"},
    {Face::Top, "top"},
}};
constexpr std::array<std::pair<Routine, std::string_view>, 8> kRoutines{{
    {Routine::GR, "GR"}, {Routine::GL, "GL"}, {Routine::CU, "CU"}, {Routine::CD, "CD"},
    {Routine::BR, "BR"}, {Routine::BL, "BL"}, {Routine::TR, "TR"}, {Routine::TL, "TL"},
}};
constexpr std::array<std::pair<SolidKind, std::string_view>, 6> kSolidKinds{{
    {SolidKind::Girder, "girder"},
    {SolidKind::Deck, "deck"},
    {SolidKind::Column, "column"},
    {SolidKind::Abutment, "abutment"},
    {SolidKind::Terrain, "terrain"},
    {SolidKind::Clutter, "clutter"},
}};

}  // namespace

std::string_view toString(SurfaceKind kind) { return name(kKinds, kind); }
std::string_view toString(Face face) { return name(kFaces, face); }
std::string_view toString(Routine routine) { return name(kRoutines, routine); }
std::string_view toString(SolidKind kind) { return name(kSolidKinds, kind); }
std::optional<SurfaceKind> surfaceKindFromString(std::string_view text) {
  return lookup(kKinds, text);
}
std::optional<Face> faceFromString(std::string_view text) { return lookup(kFaces, text); }
std::optional<Routine> routineFromString(std::string_view text) {
  return lookup(kRoutines, text);
}

const Surface* Surfaces::find(std::string_view id) const {
  for (const auto& surface : surfaces) {
    if (surface.id == id) return &surface;
  }
  return nullptr;
}

}  // namespace bi::bridge
