#pragma once
// Loading a bridge description (either form: the 3D model or the side-view photo) into the
// inspection surfaces and, for the model form, the solids the simulator ray-casts.

#include <optional>
#include <string>

#include "bridge/model.hpp"
#include "bridge/surfaces.hpp"

namespace bi::bridge {

enum class DescriptionForm { Model, Photo };

struct LoadedBridge {
  std::string name;         // the description's `name`, or the file's stem
  std::string source_path;  // as given to loadBridge
  Surfaces surfaces;
  std::optional<Solids> solids;  // only the model form has 3D solids; a photo has none
  DescriptionForm form = DescriptionForm::Model;
  std::optional<Model> model;             // the parsed model (model form only)
  std::optional<geometry::Vec3> launch;   // the file's take-off point, world frame, if any
  std::optional<double> photo_m_per_px;   // the photo's scale (photo form only)
};

// Reads and checks a description file; throws bi::InputError ("FILE:LINE:COL: what") on any
// problem. Never returns a partially checked bridge.
LoadedBridge loadBridge(const std::string& path);

// The same from text already in memory; `path_for_messages` names it in errors.
LoadedBridge parseBridge(const std::string& yaml_text, const std::string& path_for_messages);

}  // namespace bi::bridge
