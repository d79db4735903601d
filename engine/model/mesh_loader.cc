// Mesh loading with assimp through an IOSystem backed by flotilla::read_file.
#include "engine/model/mesh_loader.h"

#include <assimp/MemoryIOWrapper.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <cstring>
#include <list>

#include "engine/core/file_io.h"

namespace flotilla::model {
namespace {

// Serves assimp's file requests (the mesh, and files it refers to such as .mtl or .bin) from
// flotilla::read_file. Read-only.
class ReadFileIoSystem : public Assimp::IOSystem {
 public:
  bool Exists(const char* file) const override { return file_exists(file); }
  char getOsSeparator() const override { return '/'; }

  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (mode == nullptr || std::strchr(mode, 'w') != nullptr || std::strchr(mode, 'a') != nullptr) {
      return nullptr;
    }
    std::optional<std::string> bytes = read_file(file);
    if (!bytes) return nullptr;
    buffers_.push_back(std::move(*bytes));
    const std::string& b = buffers_.back();
    return new Assimp::MemoryIOStream(reinterpret_cast<const std::uint8_t*>(b.data()), b.size());
  }

  void Close(Assimp::IOStream* stream) override { delete stream; }

 private:
  std::list<std::string> buffers_;  // stable addresses for the streams handed out
};

bool is_y_up_format(const std::string& ext) {
  return ext == "gltf" || ext == "glb";
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

}  // namespace

const std::vector<std::string>& supported_mesh_extensions() {
  static const std::vector<std::string> kExtensions = {"obj", "stl", "ply", "dae", "gltf", "glb"};
  return kExtensions;
}

std::optional<TriangleMesh> load_mesh(const std::string& path, const std::string& shown_name,
                                      const SourceLocation& where, DiagnosticSink& sink) {
  const std::string ext = file_extension(path);
  const auto& exts = supported_mesh_extensions();
  if (std::find(exts.begin(), exts.end(), ext) == exts.end()) {
    sink.error(where, "unsupported mesh format '" + shown_name + "'",
               "use one of .obj, .stl, .ply, .dae, .gltf, .glb");
    return std::nullopt;
  }
  if (!file_exists(path)) {
    sink.error(where, "mesh file '" + shown_name + "' not found", "looked for '" + path + "'");
    return std::nullopt;
  }

  Assimp::Importer importer;
  importer.SetIOHandler(new ReadFileIoSystem);  // the importer owns and deletes it
  importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, 40.0f);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const unsigned flags = aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                         aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                         aiProcess_FindDegenerates | aiProcess_SortByPType;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (scene == nullptr) {
    sink.error(where,
               "cannot read mesh '" + shown_name + "': " + trimmed(importer.GetErrorString()));
    return std::nullopt;
  }

  TriangleMesh mesh;
  const bool rotate = is_y_up_format(ext);
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* in = scene->mMeshes[m];
    if ((in->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    for (unsigned v = 0; v < in->mNumVertices; ++v) {
      const aiVector3D& p = in->mVertices[v];
      const aiVector3D n = in->HasNormals() ? in->mNormals[v] : aiVector3D(0, 0, 1);
      // Y-up to Z-up: a +90 degree rotation about x, (x, y, z) -> (x, -z, y).
      mesh.vertices.push_back(rotate ? Eigen::Vector3f(p.x, -p.z, p.y)
                                     : Eigen::Vector3f(p.x, p.y, p.z));
      mesh.normals.push_back(rotate ? Eigen::Vector3f(n.x, -n.z, n.y)
                                    : Eigen::Vector3f(n.x, n.y, n.z));
    }
    for (unsigned f = 0; f < in->mNumFaces; ++f) {
      const aiFace& face = in->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (unsigned k = 0; k < 3; ++k) mesh.indices.push_back(base + face.mIndices[k]);
    }
  }
  if (mesh.indices.empty()) {
    sink.error(where, "mesh '" + shown_name + "' has no triangles");
    return std::nullopt;
  }
  return mesh;
}

bool mesh_bounds(const TriangleMesh& mesh, Eigen::Vector3f& lo, Eigen::Vector3f& hi) {
  if (mesh.vertices.empty()) return false;
  lo = hi = mesh.vertices.front();
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return true;
}

}  // namespace flotilla::model
