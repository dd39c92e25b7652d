#pragma once
#include <Eigen/Geometry>
#include <filesystem>
#include <vector>

namespace cellmap::robot {

// x y z and roll pitch yaw (radians, fixed axes X then Y then Z, as URDF's rpy).
Eigen::Isometry3d pose_from_rpy(const std::vector<double>& xyz, const std::vector<double>& rpy);
// x y z and a quaternion qx qy qz qw (ROS order); throws Error naming `what` unless it is unit within 1e-3.
Eigen::Isometry3d pose_from_quaternion(const std::vector<double>& xyz, const std::vector<double>& xyzw,
                                       const std::string& what);

// Reads a hologram pose exported by the headset, YAML or JSON (same reader: JSON is YAML), either
//   matrix: 4x4 (nested rows or 16 values, row-major), or
//   position: [x, y, z] or {x, y, z} plus orientation (or rotation / quaternion): [x, y, z, w] or {x, y, z, w};
// optionally wrapped in a top-level `pose:` key; a bare 4x4 list is a matrix. Throws Error naming the file,
// the line and the field for anything else, including a matrix that is not rigid.
Eigen::Isometry3d read_pose_file(const std::filesystem::path& path);

}  // namespace cellmap::robot
