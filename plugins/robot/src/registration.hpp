#pragma once
#include <Eigen/Geometry>
#include <functional>
#include <string>
#include <vector>

#include "cellmap/types/cloud.hpp"
#include "grid_search.hpp"
#include "icp.hpp"
#include "refine.hpp"

namespace cellmap::robot {

struct RegistrationOptions {
  double crop_radius = 0;         // m around the seed; 0: the robot cloud's reach from its base + crop_margin
  double crop_margin = 0.4;       // m
  int coarse_points = 3000;       // map points the coarse ICP uses (a fixed-seed random subset of the crop)
  std::vector<double> yaw_restarts;  // rad, offsets about the seed's z axis tried besides 0
  double inlier_distance = 0.01;  // m: fitness and RMSE count pairs closer than this
  double min_fitness = 0.2;       // fail below this inlier ratio
  double max_rmse = 0.006;        // m: fail above this RMSE
  bool search = true;             // grid search over x, y, yaw before ICP (else ICP from the starts directly)
  SearchOptions grid;
  CoarseOptions coarse;
  RefineOptions refine;
  int threads = 1;
  std::function<void(double)> progress;  // optional, 0..1
};

struct RegistrationResult {
  Eigen::Isometry3d base_from_map = Eigen::Isometry3d::Identity();  // p_base = base_from_map * p_map
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  bool covariance_ok = false;
  double fitness = 0;  // share of robot-cloud points with a map point within inlier_distance
  double rmse = 0;     // m, point-to-plane, over map points within inlier_distance of the robot cloud
  int iterations = 0;  // coarse (best restart) + Ceres
  int coarse_iterations = 0;
  double restart_yaw = 0;  // rad, yaw of the winning ICP start relative to the seed
  int starts = 0;          // ICP runs
  double search_score = 0; // grid score of the winning start
  std::size_t crop_points = 0;
  std::size_t correspondences = 0;
  bool ok = false;
  std::string failure;  // why ok is false
};

// Finds the robot in the map: `robot` is the robot's sampled cloud with normals in its base frame, `seed` the
// base's pose in the map (p_map = seed * p_base). Crop around the seed, coarse ICP from each yaw restart,
// Ceres refinement of the best, then the quality checks. Throws Error for unusable input (empty clouds,
// no normals, non-finite values); a poor fit is reported through ok/failure.
RegistrationResult register_robot(const PointCloud& map, const PointCloud& robot, const Eigen::Isometry3d& seed,
                                  const RegistrationOptions& opt);

// Fitness and RMSE as register_robot defines them, for a given base_from_map.
void score_fit(const std::vector<Eigen::Vector3f>& crop, const KdTree& crop_tree, const ModelIndex& model,
               const Eigen::Isometry3d& base_from_map, double inlier_distance, int threads, double& fitness,
               double* rmse);

}  // namespace cellmap::robot
