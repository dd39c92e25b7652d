#include "transform.hpp"

#include <cmath>

#include <fmt/format.h>

namespace cellmap::filters {

Eigen::Isometry3d preset_transform(const std::string& preset) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d r;
  if (preset == "y_up_to_z_up") {
    r << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    t.linear() = r;
  } else if (preset == "z_up_to_y_up") {
    r << 1, 0, 0, 0, 0, 1, 0, -1, 0;
    t.linear() = r;
  } else if (preset != "none") {
    throw Error(fmt::format("unknown frame preset '{}'", preset));
  }
  return t;
}

Eigen::Isometry3d rigid_from_rows(const std::vector<double>& v, const std::string& what) {
  if (v.size() != 16) throw Error(fmt::format("{} needs 16 values, got {}", what, v.size()));
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = v[4 * r + c];
  return checked_rigid(m, what);
}

Eigen::Matrix3d rotation_rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

PointCloud transform_cloud(const PointCloud& in, const Eigen::Isometry3d& t) {
  PointCloud out = in;
  const Eigen::Matrix3d r = t.linear();
  for (auto& p : out.points) p = (t * p.cast<double>()).cast<float>();
  for (auto& n : out.normals) n = (r * n.cast<double>()).cast<float>();
  return out;
}

TriangleMesh transform_mesh(const TriangleMesh& in, const Eigen::Isometry3d& t) {
  TriangleMesh out = in;
  const Eigen::Matrix3d r = t.linear();
  for (auto& p : out.vertices) p = (t * p.cast<double>()).cast<float>();
  for (auto& n : out.vertex_normals) n = (r * n.cast<double>()).cast<float>();
  return out;
}

}  // namespace cellmap::filters
