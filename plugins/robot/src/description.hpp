#pragma once
#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cellmap/types/robot.hpp"
#include "uri.hpp"

namespace cellmap::robot {

struct JointDesc {
  enum class Type { Fixed, Revolute, Continuous, Prismatic, Floating, Planar };
  std::string name, parent, child;
  Type type = Type::Fixed;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // child joint frame in the parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  bool limited = false;  // revolute and prismatic joints
  double lower = 0, upper = 0;
  std::string mimic;  // followed joint, empty when none
  double multiplier = 1, offset = 0;
  bool movable() const { return type == Type::Revolute || type == Type::Continuous || type == Type::Prismatic; }
};

// A URDF as loaded: link geometry in link frames, joints unposed.
struct RobotDescription {
  std::string name;
  std::string urdf_path;
  std::string root;                // root link
  std::vector<RobotLink> links;    // pose is identity here
  std::vector<JointDesc> joints;   // in parent-before-child order
  std::vector<std::string> surface_fallbacks;  // Geometry::Surface: links sampled from collision, and why
};

// Surface: each link's visual geometry where it declares one, else its collision geometry. What a depth sensor
// sees is the visual surface; collision meshes are often hulls grown past it, which bias a fit to the seen points.
enum class Geometry { Collision, Visual, Surface };

// Reads a URDF with urdfdom and loads every mesh it references. Throws Error naming the URDF (and the link
// and resolved path for a missing or broken mesh).
RobotDescription load_urdf(const std::filesystem::path& urdf, Geometry geometry, const PackageLookup& lookup);
// The same for several geometries at once (one parse, one mesh cache): one description per geometry, in order.
std::vector<RobotDescription> load_urdf(const std::filesystem::path& urdf, const std::vector<Geometry>& geometries,
                                        const PackageLookup& lookup);

// The link the robot stands on, whose frame the outputs are in, when the graph names none: the URDF root, or,
// when the root carries no geometry and is joined by exactly one fixed joint to one child (a `world` link, a
// mount, as DART and Gazebo models publish), that child. `why` says which and why, for the log.
std::string default_base(const RobotDescription& desc, std::string* why = nullptr);

// Forward kinematics at `joints` (radians / metres). Unlisted movable joints sit at 0 clamped into their limits;
// mimic joints follow their leader and may not be set. Throws Error naming an unknown joint, a fixed or mimic
// joint that was set, or a value outside a joint's limits. base_frame empty: default_base(desc).
std::shared_ptr<RobotModel> pose_robot(const RobotDescription& desc, const std::map<std::string, double>& joints,
                                       const std::string& base_frame = {});

}  // namespace cellmap::robot
