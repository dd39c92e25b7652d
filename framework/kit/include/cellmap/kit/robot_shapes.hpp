#pragma once
// Link shapes grown for inside tests: robot.self_filter, robot.clear_self and eval.voxels test points and voxels
// against the same shapes, so the test lives here once.
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <vector>

#include "cellmap/kit/triangle_bvh.hpp"

#include "cellmap/types/robot.hpp"

namespace cellmap::kit {

// A link shape grown as robot_body_filter (geometric_shapes bodies) grows it: every dimension times `scale`,
// then `padding` metres added (box half-extents, cylinder radius and half-length, sphere radius). A mesh is
// scaled about its vertex centroid and padded by `padding` along the surface (a Minkowski sum, tested on the
// mesh itself, where geometric_shapes pads its convex hull; ours is tighter around concave links). A mesh's
// triangles go into a TriangleBvh once, so a point costs a few tree nodes, not every triangle.
class InflatedShape {
 public:
  InflatedShape(const LinkShape& shape, const Eigen::Isometry3d& shape_in_base, double padding, double scale);
  bool contains(const Eigen::Vector3d& p_base) const;
  // What contains() answers for every point of a ball (base frame), when one test at its centre can tell:
  // a mesh's distance to the centre bounds every point's, and a closed mesh's winding number is the same all
  // through a ball no triangle enters (an open mesh's moves by at most what TriangleBvh::winding_side bounds).
  // Primitives, cheap per point, always answer Unsure.
  enum class Ball { Inside, Outside, Unsure };
  // What earlier ball tests on this shape (or on it regrown: the same frame and mesh) found: at q (shape frame)
  // the mesh lies d away (exactly, or at least d when !exact), and q is inside (side 1) or outside (-1; 0: not
  // asked). A ball near q is often told from them with no tree query. One per thread.
  struct BallMemo {
    struct Seen {
      Eigen::Vector3d q;
      double d;
      int side;
      bool exact;
    };
    std::array<Seen, 8> seen;
    int size = 0, next = 0;
  };
  Ball ball(const Eigen::Vector3d& centre_base, double radius, BallMemo& memo) const;
  // The same shape grown by another padding, its mesh tree shared.
  InflatedShape regrown(double padding) const;
  // Whether a ball (base frame) can meet the shape: a cheap rejection before contains() on many points.
  bool may_meet(const Eigen::Vector3d& centre_base, double radius) const {
    return (centre_base - centre_).squaredNorm() <= (radius + radius_) * (radius + radius_);
  }

 private:
  bool mesh_contains(const Eigen::Vector3d& p) const;
  void grow(double padding);
  LinkShape::Kind kind_;
  Eigen::Isometry3d base_to_shape_;
  Eigen::Vector3d unpadded_ = Eigen::Vector3d::Zero();  // half_ before the padding
  Eigen::Vector3d half_ = Eigen::Vector3d::Zero();  // box half-extents; cylinder radius, half length; sphere radius
  double padding_ = 0;
  std::shared_ptr<const TriangleBvh> mesh_;        // mesh, scaled, shape frame
  Eigen::AlignedBox3d bounds_;                      // mesh bounds, scaled
  Eigen::AlignedBox3d box_;                         // mesh bounds, padded
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();  // a ball holding the grown shape, base frame
  double radius_ = 0;
};

// Every shape of every link, inflated.
std::vector<InflatedShape> inflate_robot(const RobotModel& robot, double padding, double scale);

// The base-frame bounds of the robot's shapes (ungrown), from their corners, vertices or radii; empty when the
// robot has no shape.
Eigen::AlignedBox3d robot_bounds(const RobotModel& robot);

// Distance from p to triangle abc (Ericson's closest-point regions).
double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c);

}  // namespace cellmap::kit
