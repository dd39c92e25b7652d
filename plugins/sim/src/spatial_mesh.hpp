#pragma once
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

#include "bvh.hpp"
#include "ray_table.hpp"
#include "scene.hpp"

namespace cellmap::sim {

// A spatial-mapping mesh as the HoloLens builds it: coarse triangles, only where the device looked, displaced by a
// smooth error field (Khoshelham et al. 2019: about 5 cm global error), cut into surfaces of `chunk` metres.
struct SpatialMeshParams {
  double edge = 0.12;        // m: longest triangle edge
  double error = 0.05;       // m: RMS vertex displacement
  double chunk = 1.0;        // m: side of the cubes the surfaces are cut into (one OBJ `o` each)
  int view_stride = 5;       // every n-th frame is used to decide what was seen
  double max_range = 4.0;    // m
};

// The smooth error field a spatial mesh's vertices are displaced by: 8 plane waves (0.8-2.5 m wavelengths, random
// directions and phases), the same amplitude on each axis. `rms` is the RMS of the displacement *vector's length*
// (rms/sqrt(3) per axis, so also rms/sqrt(3) along a surface's normal, which is what a cloud-to-mesh distance
// sees). Deterministic in `seed`, so a benchmark can ask where the field moved any true point.
class MeshErrorField {
 public:
  MeshErrorField(double rms, std::uint64_t seed);
  Eigen::Vector3d operator()(const Eigen::Vector3d& x) const;

 private:
  static constexpr int kWaves = 8;
  struct Wave {
    Eigen::Vector3d k;
    double phase = 0;
  };
  std::array<Wave, kWaves> waves_;
  double amplitude_ = 0;
};

// Returns the mesh in the cell frame, groups = surfaces.
TriangleMesh spatial_mesh(const Scene& scene, const Bvh& bvh, const std::vector<Eigen::Isometry3d>& cameras,
                          const RayTable& rays, const SpatialMeshParams& p, std::uint64_t seed);

void compute_vertex_normals(TriangleMesh& m);

}  // namespace cellmap::sim
