#include "mesh_io.hpp"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <utility>

#include <fmt/format.h>

#include "cellmap/error.hpp"

namespace cellmap::robot {

namespace {
void append_node(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, TriangleMesh& out) {
  const aiMatrix4x4 world = parent * node->mTransformation;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = world * mesh->mVertices[v];
      out.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by SortByPType
      out.triangles.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) append_node(scene, node->mChildren[c], world, out);
}
}  // namespace

std::shared_ptr<TriangleMesh> load_mesh(const std::filesystem::path& path, const Eigen::Vector3d& scale) {
  if (!std::filesystem::is_regular_file(path)) throw Error(path.string() + ": file not found");
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode)
    throw Error(path.string() + ": cannot read mesh: " + importer.GetErrorString());
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->frame = path.filename().string();
  append_node(scene, scene->mRootNode, aiMatrix4x4(), *mesh);
  if (mesh->triangles.empty()) throw Error(path.string() + ": mesh holds no triangle");
  const Eigen::Vector3f s = scale.cast<float>();
  for (auto& v : mesh->vertices) {
    v = v.cwiseProduct(s);
    if (!v.allFinite()) throw Error(path.string() + ": mesh has a non-finite vertex");
  }
  // A mirroring scale turns every triangle inside out: the winding is turned back, so normals still face out.
  if (s.x() * s.y() * s.z() < 0)
    for (auto& t : mesh->triangles) std::swap(t[1], t[2]);
  if (!(mesh->area() > 0))
    throw Error(fmt::format("{}: every one of its {} triangles has zero area: no surface", path.string(),
                            mesh->triangles.size()));
  return mesh;
}

}  // namespace cellmap::robot
