#include "cellmap/kit/icp.hpp"

namespace cellmap::kit {

Eigen::Matrix3d exp_so3(const Eigen::Vector3d& w) {
  const double a = w.norm();
  if (a < 1e-12) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

Eigen::Isometry3d step_transform(const Vec6& x) {
  Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
  step.linear() = exp_so3(x.head<3>());
  step.translation() = x.tail<3>();
  return step;
}

}  // namespace cellmap::kit
