#include "bridge/load.hpp"

#include "bridge/photo.hpp"
#include "bridge/read_model.hpp"
#include "core/yaml_reader.hpp"

namespace bi::bridge {

LoadedBridge loadBridge(const std::string& path) {
  return parseBridge(yaml::readFileText(path), path);
}

LoadedBridge parseBridge(const std::string& yaml_text, const std::string& path_for_messages) {
  if (yaml_text.size() > yaml::kDefaultMaxFileBytes) {
    throw InputError({path_for_messages, 0, 0}, "description is larger than 4 MiB; refusing it");
  }
  const YAML::Node document = yaml::parseText(yaml_text, path_for_messages);
  const auto root = yaml::MapReader::root(document, path_for_messages);
  // Without `format`, a file with a `photo` block is the photo form.
  const std::string form =
      root.choice("format", root.has("photo") ? "photo" : "model", {"model", "photo"});
  LoadedBridge loaded;
  loaded.source_path = path_for_messages;
  if (form == "photo") {
    const PhotoDescription photo = readPhoto(root);
    loaded.form = DescriptionForm::Photo;
    loaded.name = photo.name;
    loaded.surfaces = buildSurfaces(photo);
    loaded.launch = photo.launch;
    loaded.photo_m_per_px = photo.m_per_px;
    return loaded;
  }
  Model model = readModel(root);
  loaded.form = DescriptionForm::Model;
  loaded.name = model.name;
  loaded.surfaces = buildSurfaces(model);
  checkNodesClear(model, loaded.surfaces, root);
  loaded.solids = buildSolids(model);
  loaded.launch = model.launch;
  loaded.model = std::move(model);
  return loaded;
}

}  // namespace bi::bridge
