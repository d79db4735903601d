// load_boat_model: URDF + meshes + sidecar into one BoatModel, every problem reported at once.
#include "engine/core/file_io.h"
#include "engine/model/boat_model.h"
#include "engine/model/sidecar_reader.h"
#include "engine/model/urdf_reader.h"

namespace flotilla::model {

BoatModel load_boat_model(const std::string& urdf_path) {
  const std::optional<std::string> text = read_file(urdf_path);
  if (!text) {
    throw LoadError(SourceLocation{urdf_path, 0, 0}, "cannot read boat model file",
                    "give the path of a .urdf file, or builtin:models/airboat/airboat.urdf");
  }
  DiagnosticSink sink;
  BoatModel model = default_boat_model();
  model.source_path = urdf_path;
  model.visuals.clear();
  const std::optional<SidecarRef> sidecar = read_urdf(*text, urdf_path, model, sink);
  if (sidecar) {
    const std::optional<std::string> params = read_file(sidecar->resolved);
    if (!params) {
      sink.error(sidecar->where, "sidecar file '" + sidecar->written + "' not found",
                 "looked for '" + sidecar->resolved + "'");
    } else {
      read_sidecar(*params, sidecar->resolved, model, sink);
    }
  }
  sink.throw_if_errors();
  return model;
}

}  // namespace flotilla::model
