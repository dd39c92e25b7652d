#pragma once
#include <Eigen/Geometry>
#include <vector>

#include "cellmap/kit/kdtree.hpp"

namespace cellmap::robot {

using kit::KdTree;

// The robot cloud (base frame) with its normals and a k-d tree over it: the fixed side of every fit.
struct ModelIndex {
  const std::vector<Eigen::Vector3f>* points = nullptr;
  const std::vector<Eigen::Vector3f>* normals = nullptr;
  KdTree tree;
};

struct CoarseOptions {
  double max_distance_start = 0.10;  // m, correspondence bound at the first iteration
  double max_distance_end = 0.02;    // m, reached geometrically after `anneal_iterations`
  int anneal_iterations = 20;
  int max_iterations = 40;
  bool upright = true;               // estimate x y z yaw only (gravity-aligned map and robot)
  bool fix_height = false;           // upright only: z too is held (the support plane fixed it)
  double point_weight = 0.1;         // share of point-to-point error added to point-to-plane, for stability far out
  int threads = 1;
};

struct CoarseResult {
  Eigen::Isometry3d base_from_map = Eigen::Isometry3d::Identity();
  int iterations = 0;
  std::size_t correspondences = 0;  // at the last iteration
};

// Robust point-to-plane ICP of `source` (map points) onto the model, from `init` (base_from_map), with a
// shrinking correspondence bound and Cauchy weights scaled to it. The sums are kit::accumulate's, so the result
// is the same to the bit for any `threads`.
CoarseResult coarse_icp(const std::vector<Eigen::Vector3f>& source, const ModelIndex& model,
                        const Eigen::Isometry3d& init, const CoarseOptions& opt);

}  // namespace cellmap::robot
