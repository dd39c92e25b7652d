// The cloud format table (cloud_format.hpp). A new format is a source file of its own with its reader (and
// writer), and its entry here; everything the nodes show and do with formats follows from the entry.
#include <algorithm>

#include "cloud_builder.hpp"
#include "cloud_format.hpp"
#include "obj_reader.hpp"

namespace cellmap::io {
namespace {

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

// PCD: the header's comment line as PCL writes it, or its first entry.
bool sniff_pcd(std::string_view head) { return starts_with(head, "# .PCD") || starts_with(head, "VERSION"); }
bool sniff_ply(std::string_view head) { return starts_with(head, "ply\n") || starts_with(head, "ply\r\n"); }
bool sniff_e57(std::string_view head) { return starts_with(head, "ASTM-E57"); }

CloudReadResult read_stl_cloud(const std::filesystem::path& path, const CloudReadOptions& opt) {
  const MeshReadResult m = read_stl(path);
  CloudBuilder b(path.string(), opt, false, false, m.mesh->vertices.size());
  std::size_t i = 0;
  for (const auto& v : m.mesh->vertices) b.keep(v.x(), v.y(), v.z(), i++, 0);
  return b.finish("stl", m.encoding);
}

// PLY has no compressed encoding: write_cloud_file writes it as binary (io.write_cloud refuses it first).
void write_ply(const PointCloud& cloud, const std::filesystem::path& path, const std::string& encoding) {
  write_ply_cloud(cloud, path, encoding == "binary_compressed" ? "binary" : encoding);
}

void write_xyz_any(const PointCloud& cloud, const std::filesystem::path& path, const std::string&) {
  write_xyz(cloud, path);
}

}  // namespace

const std::vector<CloudFormat>& cloud_formats() {
  static const std::vector<CloudFormat> table = {
      {"pcd", {"pcd"}, sniff_pcd, "PCD v0.7/v.5 (ascii, binary, binary_compressed)", read_pcd, true,  //
       write_pcd, {"binary", "ascii", "binary_compressed"}, "binary, ascii or binary_compressed",
       "PCD fields normal_x.. and a float-packed rgb as PCL writes it"},
      {"ply", {"ply"}, sniff_ply, "PLY (ascii, binary little/big endian)", read_ply_cloud, true,  //
       write_ply, {"binary", "ascii"}, "binary (little endian) or ascii", "PLY nx.. and uchar red/green/blue"},
      {"xyz", {"xyz", "txt", "pts", "asc"}, nullptr, "XYZ text", read_xyz, false,  //
       write_xyz_any, {}, nullptr, "XYZ positions only"},
      {"obj", {"obj"}, nullptr, "OBJ mesh vertices", read_obj_cloud},
      {"stl", {"stl"}, nullptr, "STL mesh vertices", read_stl_cloud},
      {"e57", {"e57"}, sniff_e57, "E57 scans (every data3D, moved by its pose)", read_e57},
  };
  return table;
}

}  // namespace cellmap::io
