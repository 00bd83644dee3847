#include "engine/model/urdf_importer.h"
#include "engine/model/model_error.h"
namespace grove::model {
ModelSpec import_urdf(const tinyxml2::XMLDocument&, const std::string& file, const LoadOptions&) {
  throw ModelError({file, 0, ""}, "URDF import not implemented yet");
}
}  // namespace grove::model
