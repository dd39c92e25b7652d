#pragma once
#include <array>
#include <vector>

#include "file_buffer.hpp"
#include "formats.hpp"

namespace cellmap::io {

struct ObjData {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<int> vertex_line;  // source line of each vertex, for error messages
  std::vector<Eigen::Vector3f> normals;         // as listed ("vn")
  std::size_t texcoords = 0;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<Eigen::Vector3f> vertex_normals;  // per vertex, resolved from the faces' references
  std::vector<std::string> group_names;
  std::vector<std::uint32_t> triangle_group;
};

// `faces` false reads only the vertex data (OBJ as a point cloud); `finite` false lets NaN vertices through.
ObjData parse_obj(const FileBuffer& f, bool faces, bool finite);

CloudReadResult read_obj_cloud(const std::filesystem::path& path, const CloudReadOptions& options);

}  // namespace cellmap::io
