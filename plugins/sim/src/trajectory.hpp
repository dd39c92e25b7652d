#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "scene.hpp"

namespace cellmap::sim {

// A person walking an arc around the cell, head bobbing and scanning left/right and up/down.
struct WalkParams {
  int frames = 90;
  double radius = 1.8;          // m from the centre
  bool auto_center = true;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double head_height = 1.6;     // m above the floor
  double look_height = 0.5;     // m: height of the point the walker looks at
  double arc_deg = 300;         // how far around the centre the walk goes
  double start_deg = 180;       // where it starts, angle about the centre from the cell's +x axis
  double sweep_deg = 25;        // head yaw amplitude
  double pitch_sweep_deg = 12;  // head pitch amplitude
};

// Camera poses (optical frame: x right, y down, z forward) in the cell frame.
std::vector<Eigen::Isometry3d> walk(const Scene& scene, const WalkParams& p);

// The HoloLens world frame as the device would set it up at the first frame: origin at the first camera
// position, y up (against gravity), -z the first horizontal viewing direction. Returns world_from_cell.
Eigen::Isometry3d hololens_world(const Eigen::Isometry3d& first_camera_in_cell);

// Per-frame localisation error: jitter (independent per frame) on top of a random-walk drift.
struct PoseErrorParams {
  double jitter_translation = 0.002;  // m, std per axis
  double jitter_rotation_deg = 0.1;   // deg, std per axis
  double drift_translation = 0.0005;  // m per frame, std per axis of the random-walk step
  double drift_rotation_deg = 0.01;   // deg per frame
};
std::vector<Eigen::Isometry3d> perturb_poses(const std::vector<Eigen::Isometry3d>& poses, const PoseErrorParams& p,
                                             std::uint64_t seed);

}  // namespace cellmap::sim
