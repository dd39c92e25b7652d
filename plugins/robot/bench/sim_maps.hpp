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
#include "range_bias.hpp"

namespace cellmap::robot::bench {

// How far a spatial-mesh map is from the truth (one field realisation).
struct MeshQuality {
  double vector_rms = 0;    // m, RMS length of the field's displacement at the true surface points
  double normal_rms = 0;    // m, RMS of its component along the true surface normal
  double c2c_median = 0;    // m, map point to the true surface (plane of the nearest ground-truth point), median
  double c2c_rms = 0;       // m, the same, RMS
  double c2c_median_robot = 0;  // m, median over the map points within 1 m of the robot's base
};

// A pose the map shows the robot at: the best rigid transform (full) and the best one about z only (upright:
// x, y, z and yaw, what a fit held level by gravity can reach), each applied to the true base pose.
struct Shown {
  Eigen::Isometry3d full = Eigen::Isometry3d::Identity(), upright = Eigen::Isometry3d::Identity();
};

struct SimMaps {
  PointCloud raw_depth;                     // 1 cm voxel centroids of the fused frames (1 m .. 3.3 m)
  // mesh error (m, RMS) -> one map per error-field realisation: 40000/m² samples, 1 cm voxel centroids
  std::map<double, std::vector<PointCloud>> meshes;
  std::map<double, std::vector<MeshQuality>> quality;
  Eigen::Isometry3d base_in_map = Eigen::Isometry3d::Identity();
  // Where each map itself shows the robot: the rigid transform that best takes the robot's true surface points
  // (those the map holds) to where the map put them, applied to base_in_map. A mesh: its field at those points;
  // raw depth: each robot pixel's range bias along its ray and its frame's reported-pose error (no random noise).
  // No fit against that map can tell it from the truth.
  std::map<double, std::vector<Shown>> mesh_shown;
  Shown raw_shown;
  // The range bias the raw map was corrected by: estimated from the recording's floor (mapping.depth_fuser's
  // calibrate_range: floor), as the raw-depth pipeline does; zero when not calibrated.
  mapping::FloorCalibration raw_calibration;
};

// The robot stands on a 0.7 m stand at the cell's origin, a work table with the paper's cuboid, a can and a
// thin bar in front of it; the headset walks around it as sim.cell's default walk does.
// range_bias false: the long-throw range bias off (sim.cell's bias_form none), to tell the map's own
// error from the fit's. calibrate: take the bias estimated on the floor off every range first.
SimMaps simulate_maps(const RobotModel& robot, const std::vector<double>& mesh_errors, int fields, int frames,
                      std::uint64_t seed, int threads, bool range_bias = true, bool calibrate = true);

// 1 cm (or `leaf`) voxel-grid centroids, as the pipelines' clean step makes the density uniform.
PointCloud voxel_centroids(const std::vector<Eigen::Vector3f>& pts, double leaf);

}  // namespace cellmap::robot::bench
