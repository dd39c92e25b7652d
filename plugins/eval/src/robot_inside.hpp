#pragma once
// The oracle for robot.clear_self: whether a point lies inside the robot's true (ungrown) shapes, by a method
// written apart from the kit's (cellmap/kit/robot_shapes.hpp: generalised winding numbers and point-triangle
// distances, which robot.clear_self frees voxels with), so that a map's robot_inside checks that node rather
// than repeating it. Meshes are judged by ray parity: three rays in fixed, skew directions, each crossing counted
// per connected part of the mesh (welded by vertex position), so two parts that overlap (a visual mesh's shell
// and its bolts) do not cancel; a part holds the point when at least two of its three rays cross it an odd
// number of times, which outvotes one ray slipping through a small hole.
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

#include "cellmap/types/robot.hpp"
#include "objects.hpp"

namespace octomap {
class OcTree;
}

namespace cellmap::eval {

class RobotInsideOracle {
 public:
  explicit RobotInsideOracle(const RobotModel& robot);
  bool inside(const Eigen::Vector3d& p_base) const;
  // Base-frame bounds of every shape (empty: the robot has none).
  const Eigen::AlignedBox3d& bounds() const { return bounds_; }

 private:
  // One ray direction: the mesh's vertices projected on the plane across it (u, v) and along it (depth), and
  // the triangles binned by their projected bounds.
  struct Rays {
    Eigen::Vector3d dir, u, v;
    std::vector<Eigen::Vector3d> projected;  // per vertex: u, v, depth
    double u0 = 0, v0 = 0, cell = 1;
    int nu = 1, nv = 1;
    std::vector<std::vector<std::uint32_t>> bins;
  };
  struct Solid {
    LinkShape::Kind kind;
    Eigen::Isometry3d base_to_shape;
    Eigen::Vector3d size;
    Eigen::AlignedBox3d box;                     // shape frame
    std::vector<std::array<std::uint32_t, 3>> triangles;  // welded vertex indices
    std::vector<std::uint32_t> part;             // per triangle: its connected part
    std::uint32_t parts = 0;
    std::array<Rays, 3> rays;
  };
  static Solid mesh_solid(const LinkShape& shape, Solid s);
  static int crossings_parity(const Solid& s, const Rays& r, const Eigen::Vector3d& q, std::vector<std::uint8_t>& odd);
  bool solid_holds(const Solid& s, const Eigen::Vector3d& p_base) const;

  std::vector<Solid> solids_;
  Eigen::AlignedBox3d bounds_;
};

// The map's occupied voxels (finest resolution; a pruned leaf counts as the voxels it stands for) holding at least
// one of samples³ points spread through the voxel (cell-centred, so a voxel that only touches the robot on a face
// does not count) inside the robot's true shapes.
std::size_t voxels_inside_robot(const octomap::OcTree& tree, const RobotInsideOracle& robot, int samples);

// The map's occupied voxels (as above) whose centre lies within `arm` (the bounds of the links not held to the
// base) grown by `margin`, none of whose points lies inside the robot, and whose centre lies farther than
// `object_margin` and half the voxel's diagonal from every ground-truth solid (what the map's leaf and padding add
// to an object): phantoms around the arm, what is left of its own points beyond the self filter or a
// tool the URDF lacks. eval_voxels' regions around the evaluated objects do not see them, and a planner meets
// them as soon as the arm moves.
std::size_t voxels_near_robot(const octomap::OcTree& tree, const RobotInsideOracle& robot,
                              const Eigen::AlignedBox3d& arm, const std::vector<GtObject>& objects, double margin,
                              double object_margin, int samples);

}  // namespace cellmap::eval
