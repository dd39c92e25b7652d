#pragma once
#include <Eigen/Geometry>
#include <filesystem>
#include <vector>

namespace cellmap::sim {

// The long-throw camera's pixel rays (unit vectors in the camera frame: x right, y down, z forward) and its
// mounting on the HoloLens rig.
struct RayTable {
  int width = 320;
  int height = 288;
  std::vector<Eigen::Vector3f> rays;  // width*height, row-major; a zero ray never measures
  Eigen::Isometry3d rig_to_camera = Eigen::Isometry3d::Identity();  // p_camera = rig_to_camera * p_rig
  double max_angle = 0;  // widest ray's angle from the optical axis, radians
};

// Reads hl2ss's calibration folder (kit::read_hl2ss_calibration): uv2xy.bin and, when present, extrinsics.bin.
RayTable load_ray_table(const std::filesystem::path& folder);
// A distortion-free stand-in with the real device's intrinsics (fx 174.3, fy 181.2, cx 163.8, cy 171.1).
RayTable pinhole_ray_table();

}  // namespace cellmap::sim
