#pragma once
#include <optional>
#include <string>

#include "cellmap/sdk.hpp"
#include "cloud_checks.hpp"

namespace cellmap::filters {

// Frame conventions the cell meets. HoloLens (Windows Perception / Unity) world coordinates are right-handed with
// y up and -z forward; the cell frame is right-handed with z up. y_up_to_z_up is the +90 degree rotation about x:
// (x, y, z) -> (x, -z, y), so HoloLens up becomes +z and HoloLens forward (-z) becomes +y. z_up_to_y_up undoes it.
Eigen::Isometry3d preset_transform(const std::string& preset);

// Rotation from roll, pitch, yaw in radians: R = Rz(yaw) Ry(pitch) Rx(roll) (ROS's fixed-axis convention).
Eigen::Matrix3d rotation_rpy(double roll, double pitch, double yaw);

// p' = t p; normals rotated. Every other field is kept.
PointCloud transform_cloud(const PointCloud& in, const Eigen::Isometry3d& t);
TriangleMesh transform_mesh(const TriangleMesh& in, const Eigen::Isometry3d& t);

class TransformNode final : public Node {
 public:
  static NodeSpec spec();
  explicit TransformNode(const Params& p);
  void run(Context& ctx) override;
  // The transform from the parameters alone: given * preset.
  const Eigen::Isometry3d& transform() const { return transform_; }

 private:
  Eigen::Isometry3d transform_ = Eigen::Isometry3d::Identity();
  std::optional<std::string> frame_;
  NanPolicy nan_;
};

}  // namespace cellmap::filters
