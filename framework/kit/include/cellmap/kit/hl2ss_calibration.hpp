#pragma once
// The one reader of hl2ss's calibration folder for a Research Mode depth camera (mapping.read_hl2ss and the
// simulator's sim.cell `calibration` both read it).
#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <optional>
#include <string>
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

// The same table and checks for values that arrive in memory (hl2ss's calibration reply on the stream's port):
// `uv2xy` is height x width x 2 floats (x/z, y/z per pixel), `scale` units per metre, `extrinsics` 16 floats in
// the row-vector convention. Errors name `scale_what` or `extrinsics_what`.
Hl2ssCalibration hl2ss_calibration_from(int width, int height, const std::vector<float>& uv2xy,
                                        std::optional<float> scale, const std::string& scale_what,
                                        const std::optional<std::array<float, 16>>& extrinsics,
                                        const std::string& extrinsics_what);

}  // namespace cellmap::kit
