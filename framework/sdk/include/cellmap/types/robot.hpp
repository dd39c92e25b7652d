#pragma once
#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cellmap/types/mesh.hpp"

namespace cellmap {

// One geometry of a link, in the link frame.
struct LinkShape {
  enum class Kind { Mesh, Box, Cylinder, Sphere };
  Kind kind = Kind::Mesh;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // shape frame in the link frame
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box: x y z; cylinder: radius, length, 0; sphere: radius, 0, 0
  std::shared_ptr<const TriangleMesh> mesh;        // Kind::Mesh: vertices in the shape frame, scale applied
  std::string source;                              // mesh file, for messages
};

// How one joint moves a link, at the pose the model is in: the link turns about `axis` through `origin` (a revolute
// or continuous joint) or slides along `axis` (prismatic), base frame, by `multiplier` times the value of `joint`
// (a key of RobotModel::joints that no mimic follows: a mimic joint's motion is its leader's).
struct JointMotion {
  std::string joint;
  bool prismatic = false;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double multiplier = 1;
};

struct RobotLink {
  std::string name;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // link frame in the base frame, after kinematics
  std::vector<LinkShape> shapes;
  // The shapes a depth sensor sees, when robot.model loaded that geometry beside `shapes` (the visual beside the
  // collision geometry); empty: `shapes` are what is seen. robot.register fits each link's own to the map.
  std::vector<LinkShape> surface;
  // The movable joints between the base and this link, each as it moves the link relative to the base.
  std::vector<JointMotion> moved_by;
  // The base link itself and its fixed descendants (children held by fixed joints only, not a mount it hangs from):
  // the rigid body the robot stands on (a pedestal or a mount plate is often a link of its own, fixed below a base
  // link with no geometry).
  bool on_base = false;
};

// A robot posed at one joint configuration, everything in its base frame.
struct RobotModel final : Data {
  CELLMAP_DATA_TYPE("robot")

  std::string name;
  std::string base_frame;
  std::string urdf_path;
  std::map<std::string, double> joints;  // every non-fixed joint's position
  std::vector<RobotLink> links;
  // The base's underside along the base's z, where robot.model found it on the geometry a sensor sees (the visual,
  // when the links hold the collision geometry: collision shapes are grown past the robot, a sphere's bottom lies
  // below the face it stands on). Unset: foot_point finds it on the links' own shapes.
  std::optional<double> foot;

  std::size_t bytes() const override;
  std::string summary() const override;
};

// The height of the lowest point of link `link`'s shapes, posed, in the base frame turned by `turn` (a robot placed
// turned in a cell). None when the link has no geometry.
std::optional<double> lowest_point(const RobotModel& robot, const std::string& link,
                                   const Eigen::Matrix3d& turn = Eigen::Matrix3d::Identity());
// Where the robot touches what it stands on: the underside of the links held to the base (RobotLink::on_base),
// along the base's z turned by `turn`. It is the lowest 1 mm layer that spreads across that axis to a quarter of
// their width or 5 cm, whichever is less, so a cable hanging below the base does not lift the robot off its face
// (four bolts at its corners do stand it: together they are as wide as the base).
// RobotModel::foot when set and `turn` is the identity; else found on the shapes. None when none of them has geometry.
std::optional<double> foot_point(const RobotModel& robot, const Eigen::Matrix3d& turn = Eigen::Matrix3d::Identity());

}  // namespace cellmap
