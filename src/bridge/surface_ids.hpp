#pragma once
// How surfaces and nodes are named, shared by the model and the photo forms
// (docs/bridge-format.md, "Surface ids and node numbers").

#include <string>

#include "bridge/surfaces.hpp"

namespace bi::bridge {

// Letters for positions along the bridge, spreadsheet style: 0 → "A", 25 → "Z", 26 → "AA".
std::string positionLetters(std::size_t index);

// A surface's id from its face and its position's letters: the right face is the letters alone
// (the paper's A..K), the others are prefixed: "L-C", "BOT-B", "TOP-B".
std::string surfaceId(Face face, const std::string& letters);

// A soffit or deck lane's id: `id` itself when the span is one lane (so plans of narrow slabs
// keep "TOP-B"), else `id` + "." + the lane's 1-based number counted from the -y (right) edge:
// "TOP-B.1" ... "TOP-B.<lanes>".
std::string laneSurfaceId(const std::string& id, int lane, int lanes);

// Numbers the nodes as the paper does: with N surfaces, surface k (0-based, in order) has nodes
// k + 1 (nodes[0]) and k + 1 + N (nodes[1]).
void numberNodes(Surfaces& surfaces);

// Reverses `polygon` when its right-hand normal points against `outward`.
void orientOutward(geometry::Polygon3& polygon, const geometry::Vec3& outward);

}  // namespace bi::bridge
