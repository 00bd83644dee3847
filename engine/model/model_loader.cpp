#include "engine/model/model_loader.h"

#include <cstring>

#include <tinyxml2.h>

#include "engine/model/mjcf_importer.h"
#include "engine/model/urdf_importer.h"
#include "engine/model/xml_util.h"

namespace grove::model {

ModelSpec load_model_from_string(const std::string& text, const std::string& virtual_name,
                                 const LoadOptions& options) {
  auto doc = xml::parse_document(text, virtual_name);
  const tinyxml2::XMLElement* root = doc->RootElement();
  if (!std::strcmp(root->Name(), "mujoco")) return import_mjcf(*doc, virtual_name, options);
  if (!std::strcmp(root->Name(), "robot")) return import_urdf(*doc, virtual_name, options);
  throw ModelError(xml::location(virtual_name, root, std::string("<") + root->Name() + ">"),
                   "unknown model format: root element must be <mujoco> (MJCF) or <robot> (URDF)");
}

ModelSpec load_model(const std::string& path, const LoadOptions& options) {
  std::string text = xml::read_file(path);
  return load_model_from_string(text, path, options);
}

}  // namespace grove::model
