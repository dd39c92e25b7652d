#pragma once
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "cellmap/types/mesh.hpp"

namespace cellmap::sim {

// A solid primitive of the cell, in the cell frame (z up, metres).
struct Solid {
  enum class Kind { Box, Cylinder };
  Kind kind = Kind::Box;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // centre of the solid
  Eigen::Vector3d size = Eigen::Vector3d::Zero();          // box: full x y z; cylinder: radius, height (z), 0
};

// A named thing in the cell; the table is one object made of several parts.
struct SceneObject {
  std::string name;
  std::string category;  // floor, wall, table, box, cylinder, bar
  std::vector<Solid> parts;
};

struct Aabb {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-1e300);
  void extend(const Eigen::Vector3d& p) { min = min.cwiseMin(p); max = max.cwiseMax(p); }
  void extend(const Aabb& b) { min = min.cwiseMin(b.min); max = max.cwiseMax(b.max); }
  bool valid() const { return (max.array() >= min.array()).all(); }
};

bool inside(const Solid& s, const Eigen::Vector3d& p, double tolerance = 0.0);
// Signed distance to the solid's surface, negative inside.
double signed_distance(const Solid& s, const Eigen::Vector3d& p);
Aabb bounds(const Solid& s);
Aabb bounds(const SceneObject& o);

// Appends a closed triangulation of `s` whose edges are at most `max_edge` long (faces subdivided), outward
// winding, to `out` under group `group`.
void tessellate(const Solid& s, double max_edge, TriangleMesh& out, std::uint32_t group);

// Appends `src` transformed by `T` to `out` under group `group`.
void append_mesh(const TriangleMesh& src, const Eigen::Isometry3d& T, TriangleMesh& out, std::uint32_t group);
void transform_mesh(TriangleMesh& m, const Eigen::Isometry3d& T);

}  // namespace cellmap::sim
