#pragma once
// Maps of a simulated cell (sim.cell's simulator, in process) for the registration trial matrix: the raw-depth
// map fused from the long-throw frames with their reported (noisy) poses, and spatial-mesh maps sampled from
// meshes with the given error fields. Everything in the cell frame (z up), which stands in for the map frame.
#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cellmap/types/cloud.hpp"
#include "cellmap/types/robot.hpp"

namespace cellmap::robot::bench {

struct SimMaps {
  PointCloud raw_depth;                     // 1 cm voxel centroids of the fused frames (1 m .. 3.3 m)
  // mesh error (m, RMS) -> one map per error-field realisation: 40000/m² samples, 1 cm voxel centroids
  std::map<double, std::vector<PointCloud>> meshes;
  Eigen::Isometry3d base_in_map = Eigen::Isometry3d::Identity();
};

// The robot stands on a 0.7 m stand at the cell's origin, a work table with the paper's cuboid, a can and a
// thin bar in front of it; the headset walks around it as sim.cell's default walk does.
// range_bias false: the long-throw range bias off (sim.cell's bias_center / bias_edge), to tell the map's own
// error from the fit's.
SimMaps simulate_maps(const RobotModel& robot, const std::vector<double>& mesh_errors, int fields, int frames,
                      std::uint64_t seed, int threads, bool range_bias = true);

// 1 cm (or `leaf`) voxel-grid centroids, as the pipelines' clean step makes the density uniform.
PointCloud voxel_centroids(const std::vector<Eigen::Vector3f>& pts, double leaf);

}  // namespace cellmap::robot::bench
