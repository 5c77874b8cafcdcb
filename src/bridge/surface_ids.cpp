#include "bridge/surface_ids.hpp"

#include <algorithm>

namespace bi::bridge {

std::string positionLetters(std::size_t index) {
  std::string letters;
  std::size_t n = index + 1;
  while (n > 0) {
    const std::size_t digit = (n - 1) % 26;
    letters.insert(letters.begin(), static_cast<char>('A' + static_cast<int>(digit)));
    n = (n - 1) / 26;
  }
  return letters;
}

std::string surfaceId(Face face, const std::string& letters) {
  switch (face) {
    case Face::Right: return letters;
    case Face::Left: return "L-" + letters;
    case Face::Bottom: return "BOT-" + letters;
    case Face::Top: return "TOP-" + letters;
  }
  return letters;
}

std::string laneSurfaceId(const std::string& id, int lane, int lanes) {
  if (lanes <= 1) return id;
  return id + "." + std::to_string(lane + 1);
}

void numberNodes(Surfaces& surfaces) {
  const int count = static_cast<int>(surfaces.surfaces.size());
  for (int k = 0; k < count; ++k) {
    auto& surface = surfaces.surfaces[static_cast<std::size_t>(k)];
    surface.nodes[0].id = k + 1;
    surface.nodes[1].id = k + 1 + count;
  }
}

void orientOutward(geometry::Polygon3& polygon, const geometry::Vec3& outward) {
  if (polygon.areaVector().dot(outward) < 0.0) {
    std::reverse(polygon.vertices.begin(), polygon.vertices.end());
  }
}

}  // namespace bi::bridge
