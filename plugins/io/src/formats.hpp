#pragma once
// The readers and writers, callable without the engine (the tests and benchmarks call them directly).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <memory>
#include <string>

#include "cellmap/types/cloud.hpp"
#include "cellmap/types/mesh.hpp"

namespace cellmap::io {

struct CloudReadOptions {
  bool drop_nan = true;                     // false: a non-finite coordinate is an Error
  // A file with no points, or whose every point is dropped, has nothing to map: an Error unless this is set.
  bool allow_empty = false;
  std::function<void(double)> progress;     // fraction of the points done; may be empty
};

struct CloudReadResult {
  std::shared_ptr<PointCloud> cloud;
  std::string file_type;     // the format's name in the cloud format table (cloud_format.hpp): pcd, ply, ...
  std::string encoding;      // ascii, binary, binary_compressed, binary_little_endian, binary_big_endian
  std::size_t nan_dropped = 0;
};

// `format`: auto (by extension, else by the file's first bytes) or a name of the cloud format table.
CloudReadResult read_cloud_file(const std::filesystem::path& path, const std::string& format,
                                const CloudReadOptions& options = {});
CloudReadResult read_pcd(const std::filesystem::path& path, const CloudReadOptions& options = {});
CloudReadResult read_ply_cloud(const std::filesystem::path& path, const CloudReadOptions& options = {});
CloudReadResult read_xyz(const std::filesystem::path& path, const CloudReadOptions& options = {});
// Every scan of the file, each moved by its pose into the file's common frame; records whose invalid state is
// set are skipped; colours when every scan has colorRed/Green/Blue.
CloudReadResult read_e57(const std::filesystem::path& path, const CloudReadOptions& options = {});
// CRC-32C (Castagnoli), the checksum at the end of every E57 page (stored big-endian).
std::uint32_t crc32c(const unsigned char* data, std::size_t n);

// `format` as above, of a format that writes (auto judged from `format_hint`, normally the final path, because
// `path` may be a staging file with another extension). `encoding` one of the format's (its table entry's).
void write_cloud_file(const PointCloud& cloud, const std::filesystem::path& path, const std::string& format,
                      const std::string& encoding, const std::filesystem::path& format_hint = {});
void write_pcd(const PointCloud& cloud, const std::filesystem::path& path, const std::string& encoding);
void write_ply_cloud(const PointCloud& cloud, const std::filesystem::path& path, const std::string& encoding);
void write_xyz(const PointCloud& cloud, const std::filesystem::path& path);

struct MeshReadResult {
  std::shared_ptr<TriangleMesh> mesh;
  std::string file_type;  // obj, ply, stl
  std::string encoding;   // ascii, binary, binary_little_endian, ...
};

// `format`: auto, obj, ply, stl. A file without a single face is an Error (nothing to sample or register).
MeshReadResult read_mesh_file(const std::filesystem::path& path, const std::string& format);
MeshReadResult read_obj(const std::filesystem::path& path);
// Every mesh reader's last step: Error "FILE: ... no faces" when the mesh has no triangle.
void require_faces(const TriangleMesh& mesh, const std::string& file);
MeshReadResult read_ply_mesh(const std::filesystem::path& path);
MeshReadResult read_stl(const std::filesystem::path& path);

// OBJ: ascii only; PLY and STL: ascii or binary.
void write_mesh_file(const TriangleMesh& mesh, const std::filesystem::path& path, const std::string& format,
                     const std::string& encoding, const std::filesystem::path& format_hint = {});
void write_obj(const TriangleMesh& mesh, const std::filesystem::path& path);
void write_ply_mesh(const TriangleMesh& mesh, const std::filesystem::path& path, const std::string& encoding);
void write_stl(const TriangleMesh& mesh, const std::filesystem::path& path, const std::string& encoding);

// Lower-case extension without the dot ("pcd"); "" when there is none.
std::string extension_of(const std::filesystem::path& path);

// A writer's `format` parameter: the format, or for "auto" the path's extension; "" unless it is one of `known`.
std::string resolve_format(const std::filesystem::path& path, const std::string& format,
                           std::initializer_list<const char*> known);

}  // namespace cellmap::io
