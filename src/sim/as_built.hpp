#pragma once
// The bridge as built: a perturbed copy of the description the planner and the autonomy read,
// for the simulator's world (docs/simulator.md, "As-built world"). Supports move along and
// across the axis, supports and girder change size, the deck sits higher or lower and its grade
// tilts — each by a Gaussian error of its own sigma, drawn from a seed of its own, clamped so
// that the geometry stays possible (supports never overlap, the girder keeps its deck and
// soffit, still rests on its supports, and clears the ground). Columns reach up to the
// perturbed soffit, so they follow the deck.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "bridge/model.hpp"
#include "bridge/surfaces.hpp"
#include "core/input_error.hpp"

namespace bi::sim {

// The mission file's `as_built` section and --as-built-error. A sigma not given (NaN) follows
// error_m (resolveSigmas says how); all zero: the world is the description, bit for bit.
// (NaN and a flag rather than std::optional: GCC 12 warns falsely about optionals in the
// settings' temporaries.)
struct AsBuiltConfig {
  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
  double error_m = 0.0;                 // sigma of the positional error, m
  double pier_along_m = kUnset;         // sigma of a support's move along the axis, m
  double pier_across_m = kUnset;        // sigma of a column's move across it, m
  double size_m = kUnset;               // sigma of every width and depth, m
  double deck_elevation_m = kUnset;     // sigma of the deck's elevation, m
  double grade_pct = kUnset;            // sigma of the grade, percentage points
  bool has_seed = false;                // false: derived from sim.seed
  std::uint64_t seed = 0;
};
void validate(const AsBuiltConfig& config, const SourceLocation& where = {});

struct AsBuiltSigmas {
  double pier_along_m = 0.0;
  double pier_across_m = 0.0;
  double size_m = 0.0;
  double deck_elevation_m = 0.0;
  double grade_pct = 0.0;
  bool zero() const;
};

// The sigmas given, the rest from error_m = M: along, across and deck elevation M; sizes M/2
// (parts are cast to tighter tolerances than they are set out); grade 100·M/L % over the
// girder's length L (the far end moves by about M).
AsBuiltSigmas resolveSigmas(const AsBuiltConfig& config, const bridge::Model& nominal);
// config.seed, or one derived from the simulator's seed (its own stream).
std::uint64_t asBuiltSeed(const AsBuiltConfig& config, std::uint64_t sim_seed);

struct AsBuiltBridge {
  AsBuiltSigmas sigmas;
  std::uint64_t seed = 0;
  // 1 when every draw stood; 0.5, 0.25, ... when the draws had to be shrunk to keep the
  // geometry possible, 0 when only the description itself was (see perturb()).
  double scale = 1.0;
  bridge::Model nominal;
  bridge::Model model;
  std::vector<double> support_y_m;  // each support's centre across the axis (0 as described)
};

// Deterministic by seed; every draw is clamped to 3 sigma and to what the neighbours leave
// room for, and the whole perturbation is halved until the model is valid.
AsBuiltBridge perturb(const bridge::Model& nominal, const AsBuiltSigmas& sigmas,
                      std::uint64_t seed);

// The solids of the perturbed model, columns moved across; the surfaces likewise (for the
// camera's coverage: the cells lie on the faces as built). Ids are the description's.
bridge::Solids asBuiltSolids(const AsBuiltBridge& bridge);
bridge::Surfaces asBuiltSurfaces(const AsBuiltBridge& bridge);

// Empty when the model is possible geometry; else what is wrong (the perturbation's check).
std::string geometryProblem(const bridge::Model& model);

}  // namespace bi::sim
