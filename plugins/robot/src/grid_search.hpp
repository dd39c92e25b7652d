#pragma once
#include <Eigen/Geometry>
#include <vector>

namespace cellmap::robot {

struct SearchOptions {
  double radius = 0.35;       // m, horizontal offsets tried around each start
  double step = 0.05;         // m
  double yaw = 0.61;          // rad (35°), yaw offsets tried around each start
  double yaw_step = 0.087;    // rad (5°)
  double voxel = 0.02;        // m, occupancy grid of the map; hits count within one voxel around
  int model_points = 1500;    // robot-cloud points scored per pose
  int candidates = 3;         // best distinct poses handed to ICP
  int threads = 1;
};

struct Candidate {
  Eigen::Isometry3d base_in_map;
  double score;  // share of scored robot points landing in occupied map voxels
};

// Exhaustive search over x, y and yaw around each start pose (base in map): every pose is scored by how many
// robot-cloud points fall into occupied (dilated) voxels of the map crop, an O(1) lookup each, so thousands of
// poses cost a few tens of milliseconds. Returns the best poses, at least `min_separation` apart, best first.
std::vector<Candidate> grid_search(const std::vector<Eigen::Vector3f>& crop, const std::vector<Eigen::Vector3f>& robot,
                                   const std::vector<Eigen::Isometry3d>& starts, const SearchOptions& opt);

}  // namespace cellmap::robot
