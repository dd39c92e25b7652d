#pragma once
#include <optional>
#include <string>
#include <vector>

#include "cellmap/sdk.hpp"
#include "cloud_checks.hpp"

namespace cellmap::filters {

// Frame conventions the cell meets. HoloLens (Windows Perception / Unity) world coordinates are right-handed with
// y up and -z forward; the cell frame is right-handed with z up. y_up_to_z_up is the +90 degree rotation about x:
// (x, y, z) -> (x, -z, y), so HoloLens up becomes +z and HoloLens forward (-z) becomes +y. z_up_to_y_up undoes it.
Eigen::Isometry3d preset_transform(const std::string& preset);

// The rigid transform a row-major 4x4 (16 values) gives; throws Error naming `what` when it is not rigid.
Eigen::Isometry3d rigid_from_rows(const std::vector<double>& v, const std::string& what);

// Rotation from roll, pitch, yaw in radians: R = Rz(yaw) Ry(pitch) Rx(roll) (ROS's fixed-axis convention).
Eigen::Matrix3d rotation_rpy(double roll, double pitch, double yaw);

// p' = t p; normals rotated. Every other field is kept. Large clouds use up to `threads` threads.
PointCloud transform_cloud(const PointCloud& in, const Eigen::Isometry3d& t, int threads = 1);
TriangleMesh transform_mesh(const TriangleMesh& in, const Eigen::Isometry3d& t);

}  // namespace cellmap::filters
