#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "cellmap/types/mesh.hpp"

namespace cellmap::sim {

struct Hit {
  float t = 0;                 // distance along the (unit) ray
  std::uint32_t triangle = 0;  // index into the mesh's triangles
  bool hit = false;
};

// A bounding-volume hierarchy over a triangle mesh for nearest-hit ray queries; read-only after build, so any
// number of threads may query it at once.
class Bvh {
 public:
  explicit Bvh(const TriangleMesh& mesh);
  Hit intersect(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, float t_max) const;
  // True when something lies on the segment strictly before t_max (shadow ray).
  bool occluded(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, float t_max) const;
  const Eigen::Vector3f& normal(std::uint32_t tri) const { return normals_[tri]; }

 private:
  struct Node {
    Eigen::Vector3f lo, hi;
    std::uint32_t first = 0, count = 0;  // leaf: triangles [first, first+count); inner: count 0, left = first
    std::uint32_t right = 0;
  };
  template <bool AnyHit>
  Hit trace(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float t_max) const;
  std::uint32_t build(std::uint32_t first, std::uint32_t count, const std::vector<Eigen::Vector3f>& centroids,
                      const std::vector<Eigen::Vector3f>& lo, const std::vector<Eigen::Vector3f>& hi);

  std::vector<Node> nodes_;
  std::vector<std::uint32_t> order_;        // triangle indices, leaves point into it
  std::vector<Eigen::Vector3f> v0_, e1_, e2_;  // per ordered triangle
  std::vector<Eigen::Vector3f> normals_;    // per original triangle
};

}  // namespace cellmap::sim
