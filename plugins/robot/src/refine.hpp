#pragma once
#include <Eigen/Geometry>
#include <vector>

#include "icp.hpp"

namespace cellmap::robot {

struct RefineOptions {
  double max_distance = 0.02;   // m, correspondence bound
  double loss_scale = 0.005;    // m, Huber loss threshold
  int outer_iterations = 4;     // re-associations
  int solver_iterations = 15;   // Ceres iterations per association
  int max_points = 20000;       // map points in the problem (evenly strided beyond this)
  int threads = 1;
};

struct RefineResult {
  Eigen::Isometry3d base_from_map = Eigen::Isometry3d::Identity();
  // Tangent-space covariance: rotation (rad, a left rotation vector in the base frame) then translation (m),
  // scaled by the residual variance, so it is in real units.
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  bool covariance_ok = false;
  int iterations = 0;              // Ceres iterations, summed
  std::size_t correspondences = 0;  // in the last problem
};

// Point-to-plane refinement with Ceres: rotation as a quaternion on EigenQuaternionManifold, Huber loss,
// correspondences re-associated between solves; covariance by ceres::Covariance at the end.
RefineResult refine_ceres(const std::vector<Eigen::Vector3f>& source, const ModelIndex& model,
                          const Eigen::Isometry3d& init, const RefineOptions& opt);

}  // namespace cellmap::robot
