#include "mesh_io.hpp"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <utility>

#include <fmt/format.h>

#include "cellmap/error.hpp"

namespace cellmap::robot {

namespace {
// assimp takes an STL as binary only when its size is what its triangle count says, and otherwise says only
// "Failed to determine STL storage representation": a truncated download or export gets its figures here.
std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

void check_binary_stl_size(const std::filesystem::path& path) {
  if (lower_extension(path) != ".stl") return;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": cannot be opened");
  char head[512] = {};
  in.read(head, sizeof head);
  const auto got = static_cast<std::size_t>(in.gcount());
  // assimp skips a UTF-8 byte-order mark and white space before an ASCII STL's "solid".
  std::size_t lead = got >= 3 && std::memcmp(head, "\xEF\xBB\xBF", 3) == 0 ? 3 : 0;
  while (lead < got && std::isspace(static_cast<unsigned char>(head[lead]))) ++lead;
  // A binary file may start with "solid" too (SolidWorks writes those); ASCII text holds no NUL byte, binary
  // triangles nearly always do.
  const bool ascii = got - lead >= 5 && std::strncmp(head + lead, "solid", 5) == 0 &&
                     std::memchr(head, '\0', got) == nullptr;
  const auto size = std::filesystem::file_size(path);
  if (ascii || size == 0) return;  // assimp reads it, or says "File is empty"
  if (got < 84)
    throw Error(fmt::format("{}: {} bytes, too short for a binary STL (84 bytes of header and count) and not "
                            "ASCII text starting with 'solid'",
                            path.string(), size));
  std::uint32_t count = 0;
  std::memcpy(&count, head + 80, sizeof count);  // little-endian, as the format and every target here
  const std::uint64_t want = 84 + 50 * static_cast<std::uint64_t>(count);
  if (size == want) return;
  throw Error(fmt::format("{}: a binary STL whose header counts {} triangles ({} bytes), but the file has {} "
                          "bytes: {}",
                          path.string(), count, want, size,
                          size < want ? "truncated" : "not an STL, or bytes after its last triangle"));
}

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
  check_binary_stl_size(path);
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode)
    throw Error(path.string() + ": cannot read mesh: " + importer.GetErrorString());
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->frame = path.filename().string();
  // glTF is y-up by its specification, and assimp hands its coordinates over as they are; a URDF link is z-up.
  // Drake, which publishes robots with glTF meshes, turns them +90 degrees about x; so does this, or each such
  // link would lie on its side (Drake's UR3e: its base's cable connector along +z, not -y where its collision
  // sphere is).
  aiMatrix4x4 up;
  if (const std::string ext = lower_extension(path); ext == ".gltf" || ext == ".glb")
    up = aiMatrix4x4(1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1);
  append_node(scene, scene->mRootNode, up, *mesh);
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
