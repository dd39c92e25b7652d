#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross(), transforms: without it cross() links to a missing symbol
#include <array>
#include <cstdint>
#include <vector>

#include "cellmap/data.hpp"

namespace cellmap {

// An indexed triangle mesh in metres. Groups keep the objects of a HoloLens spatial-mapping OBJ apart.
struct TriangleMesh final : Data {
  CELLMAP_DATA_TYPE("mesh")

  std::vector<Eigen::Vector3f> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<Eigen::Vector3f> vertex_normals;  // empty or vertices.size()
  std::vector<std::string> group_names;         // e.g. OBJ `o` names
  std::vector<std::uint32_t> triangle_group;    // empty or triangles.size(); index into group_names
  std::string frame = "map";

  std::size_t bytes() const override;
  std::string summary() const override;
  double area() const;
  // Throws Error naming `what` when an index is out of range or a per-element array has the wrong length.
  void check_consistent(const std::string& what) const;
  // Only the lengths (constant time), for a caller that checks the indices in a pass of its own.
  void check_sizes(const std::string& what) const;
};

}  // namespace cellmap
