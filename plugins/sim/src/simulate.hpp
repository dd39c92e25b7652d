#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "cellmap/types/cloud.hpp"
#include "cellmap/types/depth.hpp"
#include "cellmap/types/zones.hpp"
#include "render.hpp"
#include "scene.hpp"
#include "spatial_mesh.hpp"
#include "stream_recorder.hpp"
#include "trajectory.hpp"

namespace cellmap::sim {

struct SimParams {
  std::uint64_t seed = 1;
  std::optional<std::filesystem::path> calibration;  // hl2ss calibration folder; none: pinhole stand-in
  WalkParams walk;
  NoiseParams noise;
  PoseErrorParams pose_error;
  bool pose_noise = true;
  SpatialMeshParams mesh;
  double gt_spacing = 0.01;
  double fps = 5.0;
  std::int64_t start_ticks = 133000000000000000LL;  // 100 ns ticks since 1601 (FILETIME), as the device writes
};

// Everything one simulated session produces; frames are cell -> world through world_from_cell.
struct SimResult {
  Scene scene;
  RayTable rays;
  Eigen::Isometry3d world_from_cell = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d world_from_base = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Isometry3d> cameras_true;      // camera to world
  std::vector<Eigen::Isometry3d> cameras_reported;  // camera to world, with localisation error
  std::vector<std::int64_t> ticks;
  std::vector<FrameImages> frames;
  TriangleMesh scene_mesh;    // world frame
  TriangleMesh spatial;       // world frame
  PointCloud ground_truth;    // world frame
  ZoneSet objects;            // the robot's base frame
  std::size_t flying = 0, valid = 0;
  double render_seconds = 0;
};

SimResult simulate(const CellDescription& cell, const RobotModel* robot, const SimParams& p, int threads,
                   const std::function<void(double)>& progress = {});

std::vector<RecordingFrame> recording_frames(const SimResult& r);

// The rendered frames as a reader gives them: world frame, the reported (noisy) poses, depth and brightness
// loaded from `r`, which the sequence keeps alive.
std::shared_ptr<DepthSequence> depth_sequence(std::shared_ptr<const SimResult> r);

}  // namespace cellmap::sim
