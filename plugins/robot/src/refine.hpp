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
  int max_points = 10000;       // map points in the problem (evenly strided beyond this)
  int threads = 1;
  double correlation_cell = 0.05;  // m: residuals in one cell of this side count as one observation
  // The support plane as a prior: the base's z axis along `normal` and its origin `height` above the plane
  // (normal·p = offset in the map), to within sigma_height (m) and sigma_tilt (rad).
  bool prior = false;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  // the base's z axis the tilt prior pulls towards
  double offset = 0, height = 0, sigma_height = 0.002, sigma_tilt = 0.003;
  // One more unknown: how far the map's surfaces lie inside the true ones along their normals (a depth sensor's
  // range bias pushes every surface away from the sensor), shared by the robot's surfaces and the support plane.
  bool surface_inset = false;
};

struct RefineResult {
  Eigen::Isometry3d base_from_map = Eigen::Isometry3d::Identity();
  // Tangent-space covariance: rotation (rad, a left rotation vector in the base frame) then translation (m),
  // scaled by the residual variance, so it is in real units.
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  bool covariance_ok = false;
  int iterations = 0;              // Ceres iterations, summed
  std::size_t correspondences = 0;  // in the last problem
  std::size_t cells = 0;            // distinct correlation cells of those correspondences
  double sigma_residual = 0;        // m, of the point-to-plane residuals
  double inset = 0;                 // m, the surface inset estimated (0 unless surface_inset)
};

// Point-to-plane refinement with Ceres: rotation as a quaternion on EigenQuaternionManifold, Huber loss,
// correspondences re-associated between solves; covariance by ceres::Covariance at the end, with every residual
// weighted by the measured residual sigma inflated by sqrt(pairs / cells) (residuals within a cell share the
// map's local error), and the support prior at its own sigmas.
RefineResult refine_ceres(const std::vector<Eigen::Vector3f>& source, const ModelIndex& model,
                          const Eigen::Isometry3d& init, const RefineOptions& opt);

}  // namespace cellmap::robot
