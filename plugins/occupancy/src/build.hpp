#pragma once
// The two ways occupancy.build makes a map: marking the voxels points fall in, or casting rays from sensor
// origins as OctoMap's insertPointCloud(discretize = true) does.
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cellmap/types/scans.hpp"
#include "tree_ops.hpp"

namespace cellmap::occupancy {

struct MarkStats {
  std::size_t points = 0;
  std::size_t voxels = 0;
};

// Every voxel holding at least one point gets the log-odds of one hit (what updateNode(key, true) gives a
// new node); nothing else is touched. Throws Error naming `what` and the point for a non-finite point or one
// outside the tree's key range.
std::unique_ptr<octomap::OcTree> mark_points(const std::vector<Eigen::Vector3f>& points, double resolution,
                                             const SensorModel& model, int threads, const std::string& what,
                                             MarkStats* stats = nullptr);

struct RayScan {
  Eigen::Vector3f origin;
  PointSpan points;
};

struct RaycastStats {
  std::size_t points = 0;
  std::size_t endpoints = 0;  // unique endpoint voxels summed over scans
  std::size_t free_updates = 0;
  std::size_t occupied_updates = 0;
};

// The same cells with the same log-odds as inserting each scan in order with
// tree.insertPointCloud(scan, origin, max_range, false, true); max_range < 0: unlimited.
std::unique_ptr<octomap::OcTree> raycast_scans(const std::vector<RayScan>& scans, double resolution,
                                               const SensorModel& model, double max_range, int threads,
                                               const std::string& what, RaycastStats* stats = nullptr,
                                               const std::function<void(double)>& progress = {});

}  // namespace cellmap::occupancy
