#pragma once
// One reader for every pose file people write or a headset exports (robot.seed's `file`, eval.referencing's
// `truth_file`, sim.cell's robot_pose.yaml), through the SDK's YamlReader: errors are "file:line:col: what".
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "cellmap/yaml_reader.hpp"

namespace cellmap::kit {

// x y z and roll pitch yaw (radians, fixed axes X then Y then Z, as URDF's rpy).
Eigen::Isometry3d pose_from_rpy(const std::vector<double>& xyz, const std::vector<double>& rpy);
// x y z and a quaternion qx qy qz qw (ROS order); throws Error naming `what` unless it is unit within 1e-3.
Eigen::Isometry3d pose_from_quaternion(const std::vector<double>& xyz, const std::vector<double>& xyzw,
                                       const std::string& what);

// A pose node, either
//   matrix: 4x4 (4 rows of 4, or 16 values, row-major), or
//   position: [x, y, z] or {x, y, z} plus orientation (or rotation / quaternion): [x, y, z, w] or {x, y, z, w};
// a bare list is a matrix. A matrix must be rigid (checked_rigid).
Eigen::Isometry3d read_pose(const YamlReader& reader, const YAML::Node& node);
// A pose file, YAML or JSON (JSON is YAML): a pose node, optionally under a top-level `pose:` key.
Eigen::Isometry3d read_pose_file(const std::filesystem::path& path);

}  // namespace cellmap::kit
