#pragma once
// hl2ss's spatial-mapping stream (port 3813): the messages both ends of it read and write.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "cellmap/types/mesh.hpp"
#include "wire.hpp"

namespace cellmap::hl2ss {

constexpr std::uint8_t kSetVolumes = 0x00, kListSurfaces = 0x01, kGetMeshes = 0x02;
constexpr std::uint32_t kVolumeBox = 0;
constexpr std::size_t kSurfaceInfoBytes = 24, kMeshHeaderBytes = 136;

using SurfaceId = std::array<unsigned char, 16>;

struct MeshTask {
  SurfaceId id{};
  double triangles_per_m3 = 1000;
  std::uint32_t vertex_format = 0, index_format = 0, normal_format = 0;
};

// One surface's mesh as the device sends it: positions in the surface's frame, to be multiplied by `scale`,
// divided by w and moved by `pose` (row-vector convention, surface to world).
struct SurfaceMesh {
  std::uint32_t index = 0, status = 0;
  std::uint32_t vertex_format = 0, index_format = 0, normal_format = 0;
  Eigen::Vector3f scale = Eigen::Vector3f::Ones();
  Eigen::Matrix4f pose_stored = Eigen::Matrix4f::Identity();
  std::array<float, 10> bounds{};  // oriented box: centre, extents, orientation (x y z w)
  Bytes vertices, indices, normals;
};

// The bytes of one format's element, 0 for a format neither end supports.
std::size_t vertex_bytes(std::uint32_t format);
std::size_t index_bytes(std::uint32_t format);

// A mesh in world coordinates into blobs of the given formats, centred on its bounds (the pose moves it back) and,
// for SNORM16, scaled into [-1, 1] (the scale undoes it). Throws Error for an unsupported format.
SurfaceMesh encode_surface(const TriangleMesh& world, std::uint32_t vertex_format, std::uint32_t index_format,
                           std::uint32_t normal_format);
// The world-coordinate mesh of a received surface, appended to `out` as group `group`. Throws Error naming
// `what` for a blob whose size does not fit its format or an index beyond the vertices.
void decode_surface(const SurfaceMesh& s, const std::string& what, std::uint32_t group, TriangleMesh& out);

void write_mesh_header(Writer& w, const SurfaceMesh& s);
// The header alone: the blobs stay empty, their sizes (vertex, index, normal bytes) go to `blob_bytes`, for the
// caller to check before it allocates anything.
SurfaceMesh read_mesh_header(Reader& r, std::array<std::uint32_t, 3>& blob_bytes);

}  // namespace cellmap::hl2ss
