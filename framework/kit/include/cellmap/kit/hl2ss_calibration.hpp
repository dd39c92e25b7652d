#pragma once
// The one reader of hl2ss's calibration folder for a Research Mode depth camera (mapping.read_hl2ss and the
// simulator's sim.cell `calibration` both read it).
#include <Eigen/Geometry>
#include <filesystem>
#include <vector>

namespace cellmap::kit {

struct Hl2ssCalibration {
  int width = 0;
  int height = 0;
  std::vector<Eigen::Vector3f> rays;  // normalize([x, y, 1]) from uv2xy.bin; a non-finite entry is the zero ray
  bool has_scale = false;
  double depth_scale = 0.001;  // metres per unit: 1 / scale.bin
  bool has_extrinsics = false;
  Eigen::Isometry3d rig_to_camera = Eigen::Isometry3d::Identity();  // extrinsics.bin, transposed to column form
};

// uv2xy.bin is height x width x 2 float32; scale.bin one float32; extrinsics.bin 4x4 float32 stored in the
// row-vector convention (p_cam^T = p_rig^T * E), so the column-form rig-to-camera matrix is E^T (checked rigid).
// uv2xy.bin must exist; scale.bin and extrinsics.bin must too unless `optional_extras`. Every error names the
// file: one that cannot be opened, a wrong size (with the layout expected), a scale that is not positive.
Hl2ssCalibration read_hl2ss_calibration(const std::filesystem::path& folder, int width, int height,
                                        bool optional_extras = false);

}  // namespace cellmap::kit
