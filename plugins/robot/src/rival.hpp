#pragma once
#include <Eigen/Geometry>
#include <vector>

#include "icp.hpp"
#include "refine.hpp"
#include "registration.hpp"

namespace cellmap::robot {

// One coarse ICP run, as base poses in the fit's frame (the support plane's; the map's without one).
struct CoarseRun {
  Eigen::Isometry3d start;  // where ICP started
  CoarseResult icp;         // where it settled: base_from_plane
  double score = -1;        // kernel_score there
  double search_score = 0;  // the grid search's score of the start
};

// What the rival check reads of the fit: its map points (map frame), the same in the fit's frame as a tree, the
// robot, and the two frames' relation.
struct FitView {
  const std::vector<Eigen::Vector3f>& map;
  const KdTree& plane_tree;
  const ModelIndex& model;
  const Eigen::Isometry3d& map_in_plane;
  double score_distance;  // m, kernel_score's
};

// The best distinct rival of runs[best] (res.score, rival_*, rivals_merged, margin), judged after the fine fit
// (res.base_from_map and its covariance); `ropt` is the fine fit's options, used again from a close rival.
void find_rival(const std::vector<CoarseRun>& runs, std::size_t best, const FitView& fit, const RefineOptions& ropt,
                const RegistrationOptions& opt, RegistrationResult& res);

}  // namespace cellmap::robot
